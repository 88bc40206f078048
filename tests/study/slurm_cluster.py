"""A one-node SLURM cluster on localhost for the tests: munged, slurmctld and slurmd from
Debian's packages, each with its own key, sockets, state and logs in a temporary folder and a
minimal slurm.conf (no cgroups, no accounting). `start` returns the environment (SLURM_CONF)
that sbatch, squeue and scontrol need; `stop` shuts the daemons down. When they cannot run
here, `start` raises Unavailable with the exact reason, for the test to skip with it."""
import os
import shutil
import socket
import subprocess
import time


class Unavailable(Exception):
    pass


def _free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _tail(path, n=15):
    try:
        with open(path) as f:
            return "".join(f.readlines()[-n:])
    except OSError:
        return "(no log)"


class Cluster:
    def __init__(self, root):
        self.root = root
        self.conf = os.path.join(root, "slurm.conf")
        self.socket = os.path.join(root, "munge", "munge.socket")
        self.env = dict(os.environ, SLURM_CONF=self.conf)
        self.started = []

    def start(self):
        for tool in ("munged", "slurmctld", "slurmd", "sbatch", "scontrol", "squeue"):
            if shutil.which(tool) is None and not os.path.exists(f"/usr/sbin/{tool}"):
                raise Unavailable(f"{tool} is not installed (Debian: munge, slurm-wlm)")
        if os.geteuid() != 0:
            raise Unavailable("slurmd must run as root to start jobs as their user; "
                              f"this test runs as uid {os.geteuid()}")
        for d in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(self.root, d))
        os.chmod(os.path.join(self.root, "munge"), 0o700)
        key = os.path.join(self.root, "munge", "munge.key")
        with open(key, "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(key, 0o400)
        host = socket.gethostname().split(".")[0]
        cpus = os.cpu_count() or 1
        r = self.root
        with open(self.conf, "w") as f:
            f.write(f"""ClusterName=gaitkit-test
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={_free_port()}
SlurmdPort={_free_port()}
AuthType=auth/munge
AuthInfo=socket={self.socket}
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation={r}/state
SlurmdSpoolDir={r}/spool
SlurmctldPidFile={r}/slurmctld.pid
SlurmdPidFile={r}/slurmd.pid
SlurmctldLogFile={r}/log/slurmctld.log
SlurmdLogFile={r}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
MinJobAge=600
NodeName={host} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory=8000 State=UNKNOWN
PartitionName=test Nodes={host} Default=YES MaxTime=60 State=UP
""")
        self._daemon("munged", ["munged", f"--key-file={key}", f"--socket={self.socket}",
                                f"--pid-file={r}/munge/munged.pid",
                                f"--log-file={r}/log/munged.log",
                                f"--seed-file={r}/munge/seed", "--force"],
                     f"{r}/log/munged.log")
        self._daemon("slurmctld", ["slurmctld", "-f", self.conf], f"{r}/log/slurmctld.log")
        self._daemon("slurmd", ["slurmd", "-f", self.conf], f"{r}/log/slurmd.log")
        deadline = time.monotonic() + 30
        while time.monotonic() < deadline:
            out = subprocess.run(["sinfo", "-h", "-o", "%T"], capture_output=True, text=True,
                                 env=self.env)
            if out.returncode == 0 and out.stdout.strip() in ("idle", "mixed"):
                return self.env
            time.sleep(0.5)
        raise Unavailable("the node never became idle: sinfo says "
                          f"{out.stdout.strip() or out.stderr.strip()!r}; slurmd log:\n"
                          f"{_tail(f'{r}/log/slurmd.log')}")

    def _daemon(self, name, argv, log):
        run = subprocess.run(argv, capture_output=True, text=True, env=self.env)
        if run.returncode != 0:
            raise Unavailable(f"{name} did not start (exit {run.returncode}): "
                              f"{run.stderr.strip()}\n{_tail(log)}")
        self.started.append(name)

    def stop(self):
        if "slurmctld" in self.started:
            subprocess.run(["scontrol", "shutdown"], capture_output=True, env=self.env)
        # scontrol shutdown stops slurmctld and every slurmd; wait for their pid files' owners.
        for pid_file in ("slurmctld.pid", "slurmd.pid"):
            self._wait_gone(os.path.join(self.root, pid_file))
        if "munged" in self.started:
            subprocess.run(["munged", f"--socket={self.socket}", "--stop"], capture_output=True)
            self._wait_gone(os.path.join(self.root, "munge", "munged.pid"))

    @staticmethod
    def _wait_gone(pid_file, seconds=20):
        try:
            with open(pid_file) as f:
                pid = int(f.read().strip())
        except (OSError, ValueError):
            return
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                os.kill(pid, 0)
            except ProcessLookupError:
                return
            time.sleep(0.2)
        os.kill(pid, 15)  # the daemon this test started, by its own pid
