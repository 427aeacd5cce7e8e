"""StopWithSignal.py SIGNAL PATTERN WORKDIR COMMAND [ARGS...]

Runs COMMAND (stdout to WORKDIR/stdout.txt, stderr to WORKDIR/stderr.txt) with SIGINT and SIGTERM at their
default action (even where this test was started with one ignored), waits until its stderr matches the regular
expression PATTERN, or until the file PATH exists when PATTERN is "file:PATH" (at most 120 s), sends it SIGNAL (INT or TERM), waits for it and prints "signal <name>" when it
ended by a signal, else "exit <status>". The command never outlives the script.
"""
import pathlib
import re
import signal
import subprocess
import sys
import time


def main() -> int:
    name, work = sys.argv[1], pathlib.Path(sys.argv[3])
    if sys.argv[2].startswith("file:"):
        marker = pathlib.Path(sys.argv[2][len("file:"):])
        ready = marker.exists
    else:
        pattern = re.compile(sys.argv[2], re.MULTILINE)
        ready = lambda: pattern.search(err_path.read_text(errors="replace")) is not None
    command = sys.argv[4:]
    err_path = work / "stderr.txt"

    def defaults() -> None:
        signal.signal(signal.SIGINT, signal.SIG_DFL)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)

    with open(work / "stdout.txt", "wb") as out, open(err_path, "wb") as err:
        process = subprocess.Popen(command, stdout=out, stderr=err, preexec_fn=defaults)
        try:
            deadline = time.monotonic() + 120.0
            while time.monotonic() < deadline and process.poll() is None:
                if ready():
                    break
                time.sleep(0.02)
            if process.poll() is None:
                process.send_signal(getattr(signal, "SIG" + name))
            status = process.wait(timeout=180.0)
        finally:
            if process.poll() is None:
                process.kill()
                process.wait()
    if status < 0:
        print("signal " + signal.Signals(-status).name)
    else:
        print("exit %d" % status)
    return 0


if __name__ == "__main__":
    sys.exit(main())
