#!/usr/bin/env bash
# Makes `import gouge` work in every later /usr/bin/python3 (and Jupyter) session of this user:
# writes gouge.pth, holding the absolute path of build/python, into the user site-packages.
# Build first (scripts/build.sh). docs/python.md.
set -euo pipefail
cd "$(dirname "$0")/.."
package_root="$(pwd)/build/python"
[ -f "$package_root/gouge/__init__.py" ] || { echo "python-path.sh: $package_root/gouge: not built (scripts/build.sh; it needs pybind11-dev)" >&2; exit 1; }
site="$(/usr/bin/python3 -m site --user-site)"
mkdir -p "$site"
echo "$package_root" > "$site/gouge.pth.tmp" && mv "$site/gouge.pth.tmp" "$site/gouge.pth"
echo "wrote $site/gouge.pth -> $package_root"
