#!/usr/bin/python3
"""`gouge campaign --scheduler slurm` against a real Slurm (Debian's slurmctld, slurmd and
slurm-client): a one-node cluster started under a temporary folder and always stopped at the end.

A four-run campaign: "quick" finishes; "bad" fails on purpose (a compaction budget it cannot
meet); "long" is cancelled with scancel while it runs; "limit" gets Slurm's time-limit warning
(SIGUSR1 to the batch shell, as sbatch --signal=B:USR1 sends it) while it runs. Checked:
  - the submission is one job array, one task per run, recorded in OUT/slurm/submissions.json;
  - local mode refuses the folder while its tasks run;
  - --status: quick done, bad failed with gouge's reason and its log, long failed with Slurm's
    CANCELLED and exit code, limit stopped before the time limit (not failed);
  - the same command again submits only long and limit (resumed from their checkpoints), not
    quick (done) nor bad (failed in gouge: needs --retry-failed), with --chain 1: a follow-up
    job that runs the command once more when they end, which finds nothing left to submit and
    writes the tables;
  - those tables equal, byte for byte, the local mode's for the same campaign file, and the
    resumed runs' timeseries equal the uninterrupted local ones.
Exit 77 (skipped) only when the Slurm programs are not installed."""
import glob, json, os, shutil, signal, socket, subprocess, sys, tempfile, time

SOURCE = os.environ.get('GOUGE_SOURCE_DIR') or os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))
GOUGE = os.environ.get('GOUGE_BINARY') or os.path.join(SOURCE, 'build', 'gouge')
PROGRAMS = ['slurmctld', 'slurmd', 'sbatch', 'scontrol', 'scancel', 'squeue', 'sinfo']

CELL = ['cell.particles=200', 'cell.length_x_diameters=6', 'cell.width_y_diameters=4',
        'cell.initial_solid_fraction=0.35', 'output.timeseries_every_steps=50',
        'output.snapshot_from_strain=0.005']
RUNS = {  # long and limit first: tasks 0 and 1 start at once on the two CPUs
    'long': CELL + ['run.shear_strain=0.3', 'output.snapshot_every_steps=4000',
                    'output.checkpoint_every_steps=1000'],
    'limit': CELL + ['run.shear_strain=0.3', 'output.snapshot_every_steps=4000',
                     'output.checkpoint_every_steps=1000'],
    'quick': CELL + ['run.shear_strain=0.05', 'output.snapshot_every_steps=1400',
                     'output.checkpoint_every_steps=2000'],
    'bad': CELL + ['loading.compaction_chunk_steps=500', 'loading.compaction_max_steps=600',
                   'output.checkpoint_every_steps=1000'],
}
TABLES = ['table1.csv', 'table2.csv', 'figs_s1_s2.csv', 'figs_7_8.csv', 'statements.csv']


def free_port():
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return s.getsockname()[1]


class Cluster:
    """slurmctld + slurmd for one node, localhost, everything under `root`."""

    def __init__(self, root):
        self.root = root
        for d in ('state', 'spool', 'log'):
            os.makedirs(os.path.join(root, d))
        self.conf = os.path.join(root, 'slurm.conf')
        with open(self.conf, 'w') as f:
            f.write(f"""ClusterName=gougetest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/none
CredType=cred/none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc={root}/log/jobcomp.txt
SchedulerParameters=batch_sched_delay=0
SlurmdParameters=config_overrides
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MinJobAge=3600
KillWait=10
ReturnToService=2
MpiDefault=none
StateSaveLocation={root}/state
SlurmdSpoolDir={root}/spool
SlurmctldPidFile={root}/slurmctld.pid
SlurmdPidFile={root}/slurmd.pid
SlurmctldLogFile={root}/log/slurmctld.log
SlurmdLogFile={root}/log/slurmd.log
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
""")
        os.environ['SLURM_CONF'] = self.conf
        # A trivial MPI run inside a task would need these as root; gouge's runs here are 1 rank.
        os.environ['OMPI_ALLOW_RUN_AS_ROOT'] = '1'
        os.environ['OMPI_ALLOW_RUN_AS_ROOT_CONFIRM'] = '1'

    def start(self):
        subprocess.run(['slurmctld', '-f', self.conf], check=True)
        subprocess.run(['slurmd', '-f', self.conf, '-N', 'localhost'], check=True)
        deadline = time.time() + 30
        while time.time() < deadline:
            r = subprocess.run(['sinfo', '-h', '-o', '%T'], capture_output=True, text=True)
            if r.stdout.strip() == 'idle':
                return
            time.sleep(0.1)
        raise AssertionError('the test cluster did not come up:\n' + self.logs())

    def logs(self):
        text = ''
        for name in ('slurmctld.log', 'slurmd.log'):
            path = os.path.join(self.root, 'log', name)
            if os.path.exists(path):
                text += f'--- {name} (end)\n' + open(path).read()[-3000:]
        return text

    def stop(self):
        """Cancels what is left, shuts both daemons down, and kills them (by their pid files'
        ids) if they are still there after 10 s."""
        subprocess.run(['scancel', '--full', '--user=root'], capture_output=True)
        subprocess.run(['scontrol', 'shutdown'], capture_output=True)
        pids = []
        for name in ('slurmctld.pid', 'slurmd.pid'):
            try:
                pids.append(int(open(os.path.join(self.root, name)).read().strip()))
            except (OSError, ValueError):
                pass
        deadline = time.time() + 10
        while pids and time.time() < deadline:
            pids = [p for p in pids if alive(p)]
            time.sleep(0.1)
        for p in pids:
            os.kill(p, signal.SIGKILL)


def alive(pid):
    try:
        os.kill(pid, 0)
        return True
    except OSError:
        return False


def gouge(*args, expect=None):
    r = subprocess.run([GOUGE, *args], capture_output=True, text=True)
    out = r.stdout + r.stderr
    if expect is not None and r.returncode != expect:
        raise AssertionError(f'gouge {" ".join(args)}: exit {r.returncode}, expected {expect}:\n{out}')
    return out


START = time.time()


def step(what):
    print(f'{time.time() - START:6.1f} s  {what}', flush=True)


def check(condition, what, context=''):
    if not condition:
        raise AssertionError(what + ('\n' + context if context else ''))


def wait_for(what, predicate, seconds=60):
    deadline = time.time() + seconds
    while time.time() < deadline:
        if predicate():
            return
        time.sleep(0.05)
    raise AssertionError('timed out waiting for ' + what)


def started(out, run):
    """The run has written a row: it is past its start (gouge run checkpoints and stops on a
    signal in any stage), and the signal has most of the run to arrive in."""
    try:
        return len(open(os.path.join(out, 'runs', run, 'timeseries.csv')).readlines()) >= 2
    except OSError:
        return False


def active_jobs():
    r = subprocess.run(['squeue', '-h', '-t', 'PD,R,CG,CF', '-o', '%i'], capture_output=True, text=True)
    return r.stdout.split()


def scancel(*args):
    """scancel; its exit status is not the test (with --batch it can report a transitional
    state although the signal went out): the caller waits for the effect."""
    r = subprocess.run(['scancel', *args], capture_output=True, text=True)
    step(f'scancel {" ".join(args)}: exit {r.returncode} {(r.stdout + r.stderr).strip()}')


def task_record(out, run):
    try:
        return json.load(open(os.path.join(out, 'slurm', 'tasks', run + '.json')))
    except (OSError, ValueError):
        return {}


def status_lines(out):
    """--status: {run: (status, scheduler text, detail line)}."""
    text = gouge('campaign', '--status', out)
    runs, lines = {}, text.splitlines()
    for k, line in enumerate(lines):
        words = line.split()
        if len(words) >= 2 and words[0] in RUNS:
            detail = lines[k + 1].strip() if k + 1 < len(lines) and lines[k + 1].startswith('     ') else ''
            runs[words[0]] = (words[1], ' '.join(words[2:]), detail)
    return runs, text


def main():
    missing = [p for p in PROGRAMS if shutil.which(p) is None]
    if missing:
        print('skipped: Slurm is not installed (no ' + ', '.join(missing) +
              '; Debian: apt-get install slurmctld slurmd slurm-client)')
        return 77
    check(os.path.exists(GOUGE), f'no gouge binary at {GOUGE} (set GOUGE_BINARY)')
    tmp = tempfile.mkdtemp(prefix='gouge_slurm_')
    cluster = Cluster(os.path.join(tmp, 'cluster'))
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(1))  # ctest's timeout: still stop the cluster
    try:
        cluster.start()
        run_campaigns(tmp)
        print('slurm campaign test: passed')
        return 0
    except AssertionError:
        print(cluster.logs(), file=sys.stderr)
        raise
    finally:
        cluster.stop()
        shutil.rmtree(tmp, ignore_errors=True)


def run_campaigns(tmp):
    examples = os.path.join(SOURCE, 'examples')
    campaign = os.path.join(tmp, 'campaign.toml')
    with open(campaign, 'w') as f:
        f.write('[campaign]\njobs = 2\nsteady_state_strain = 0.02\n'
                f'paper_tables = "{examples}/paper_tables.csv"\n')
        for name, sets in RUNS.items():
            f.write(f'[[run]]\nname = "{name}"\nconfig = "{examples}/om015.toml"\npaper = "om015"\n'
                    f'set = {json.dumps(sets)}\n')
    out = os.path.join(tmp, 'out')
    submit = ['campaign', campaign, '-o', out, '--scheduler', 'slurm', '--time', '00:10:00',
              '--signal-before-limit', '60']

    # 1. One job array, one task per run.
    step('submitting')
    text = gouge(*submit, expect=0)
    record = json.load(open(os.path.join(out, 'slurm', 'submissions.json')))
    check(len(record['submissions']) == 1, 'one submission', text)
    first = record['submissions'][0]
    job = first['job']
    check([t['run'] for t in first['tasks']] == list(RUNS), 'a task per run, in the file\'s order', text)
    check('#SBATCH --array=0-3\n' in open(os.path.join(out, first['script'])).read(), 'array 0-3')

    # 2. While long and limit shear: local mode keeps out; scancel one, warn the other.
    step('submitted')
    wait_for('long to start', lambda: started(out, 'long'))
    text = gouge('campaign', campaign, '-o', out, expect=1)
    check('as Slurm task' in text, 'local mode refuses a folder with running Slurm tasks', text)
    runs, text = status_lines(out)
    check(runs['long'][0] == 'running', 'long shows as running', text)
    step('long started')
    scancel(f'{job}_0')
    wait_for('limit to start', lambda: started(out, 'limit'))
    scancel('--batch', '--signal=USR1', f'{job}_1')
    wait_for('limit to stop at the warning',
             lambda: task_record(out, 'limit').get('state') == 'stopped before the time limit')
    wait_for('the first array to end', lambda: not active_jobs())

    step('first array ended')
    runs, text = status_lines(out)
    print(text, flush=True)
    check(runs['quick'][0] == 'done', 'quick done', text)
    check(runs['bad'][0] == 'failed' and 'FAILED' in runs['bad'][1] and 'exit 1:0' in runs['bad'][1],
          'bad failed, with Slurm\'s state and exit code', text)
    check('gouge run: ' in runs['bad'][2] and os.path.join(out, 'logs', 'bad.log') in runs['bad'][2],
          'bad: gouge\'s reason and the log path', text)
    check(runs['long'][0] == 'failed' and 'CANCELLED' in runs['long'][1], 'long failed: CANCELLED', text)
    check('Slurm: CANCELLED, exit ' in runs['long'][2] and 'the next submission resumes it' in runs['long'][2]
          and os.path.join(out, 'logs', 'long.log') in runs['long'][2], 'long: reason, resumable, log', text)
    check(runs['limit'][0] == 'stopped' and 'COMPLETED' in runs['limit'][1]
          and 'stopped before the time limit' in runs['limit'][2], 'limit stopped at the warning', text)
    for name in ('long', 'limit'):
        state = json.load(open(os.path.join(out, 'runs', name, 'run_status.json')))['state']
        check(state == 'stopped', f'{name} checkpointed and stopped, not killed ({state})')

    # 3. The same command again: only long and limit, resumed; then --chain's follow-up job.
    text = gouge(*submit, '--chain', '1', expect=0)
    record = json.load(open(os.path.join(out, 'slurm', 'submissions.json')))
    second = record['submissions'][-1]
    check([t['run'] for t in second['tasks']] == ['long', 'limit'], 'only long and limit resubmitted', text)
    check(all(t['action'].startswith('resumed') for t in second['tasks']), 'both resumed', text)
    check('failed before (not retried' in text, 'bad is not resubmitted', text)
    check(second['follow_up_job'] != '', 'a follow-up job', text)
    wait_for('the second array and the follow-up to end', lambda: not active_jobs(), 90)
    step('second array and follow-up ended')
    runs, text = status_lines(out)
    check(runs['long'][0] == 'done' and runs['limit'][0] == 'done', 'long and limit done', text)
    chain_out = os.path.join(out, 'slurm', f"chain_{second['follow_up_job']}.out")
    chain_text = open(chain_out).read() if os.path.exists(chain_out) else '(no output)'
    check('tables in ' in chain_text and 'nothing to submit' not in chain_text,
          'the follow-up found nothing to submit and wrote the tables', chain_text)
    check(len(json.load(open(os.path.join(out, 'slurm', 'submissions.json')))['submissions']) == 2,
          'the follow-up submitted nothing', chain_text)

    # 4. The local mode's tables for the same file: the same bytes.
    step('local mode')
    local = os.path.join(tmp, 'local')
    gouge('campaign', campaign, '-o', local, '-j', '2', expect=1)
    for table in TABLES:
        a, b = (open(os.path.join(d, table)).read() for d in (out, local))
        check(a == b, f'{table}: Slurm and local differ', f'slurm:\n{a}\nlocal:\n{b}')
    for name in ('long', 'limit'):
        a, b = (open(os.path.join(d, 'runs', name, 'timeseries.csv')).read() for d in (out, local))
        check(a == b, f'{name}: the resumed run differs from the uninterrupted one')
    step('compared')


if __name__ == '__main__':
    sys.exit(main())
