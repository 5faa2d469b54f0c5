"""gouge from Python: run folders, the force-network analysis, other codes' dumps, simulations
and the paper's figures (docs/python.md).

    import gouge
    run = gouge.Run("my_run")              # config, time series, snapshots, analysis tables
    a = gouge.analyze(run.snapshots[-1])   # F_c, F_c/F_max, K+1, spanning clusters
    snaps = gouge.read(format="liggghts", contacts="post/contacts_*.dump",
                       particles="post/data.file", plate_types=2, columns="id force contactPoint")
    gouge.simulate({"run": {"shear_strain": 0.1}}, "short_run", progress=print)
    gouge.figures(run)                     # -> my_run/figures/*.png

The numbers come from the same C++ code as the gouge command (the compiled module
gouge._gouge); its errors are raised as gouge.Error (a ValueError) with the command's message.
"""
from ._gouge import Error, Snapshot
from .foreign import read
from .network import NetworkAnalysis, analyze
from .run import Run, read_snapshot
from .simulation import resume, simulate


def figures(run, out_dir=None, format="png", strain_window=None):
    """The paper's figures of a run (a Run or a folder) as files; returns their paths.
    gouge.paper_figures says what each figure is."""
    from . import paper_figures  # matplotlib only when figures are asked for
    return paper_figures.write_figures(run, out_dir=out_dir, format=format, strain_window=strain_window)


__all__ = ["Error", "Snapshot", "Run", "read_snapshot", "analyze", "NetworkAnalysis", "read",
           "simulate", "resume", "figures"]
