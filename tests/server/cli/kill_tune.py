"""`vesseltune tune ARGS` killed with SIGKILL in the middle, for the resume tests."""
import re
import signal
import subprocess


def kill_after(exe, args, budget, at):
    """Runs `exe tune *args` and kills it once its progress on stderr shows `at`
    of `budget` evaluations done; returns (the job id it printed, evaluations done)."""
    p = subprocess.Popen([exe, "tune", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    job, done = None, 0
    for line in p.stderr:
        m = re.match(r"tune: job (\d+)", line)
        if m:
            job = m.group(1)
        m = re.match(r"tune: (\d+)/%d evaluations" % budget, line)
        if m and int(m.group(1)) >= at:
            done = int(m.group(1))
            break
    p.send_signal(signal.SIGKILL)
    p.wait()
    p.stdout.close()
    p.stderr.close()
    return job, done
