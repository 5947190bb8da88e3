"""Campaigns from Python: columba.bench runs the CLI's `columba bench` (resumable, with its
progress bar in a terminal); columba.table gives `columba table`'s statistics as data."""

import os
import pathlib
import pty
import subprocess
import sys

from . import _columba


def _forward_stderr(command):
    """Runs command with its stderr shown here (on a terminal of its own when ours is one, so
    that it draws its progress bar); returns its exit code and the end of what it wrote."""
    if sys.stderr.isatty():
        reader, writer = pty.openpty()
    else:
        reader, writer = os.pipe()
    with subprocess.Popen(command, stderr=writer) as process:
        os.close(writer)
        tail = b""
        while True:
            try:
                chunk = os.read(reader, 4096)
            except OSError:  # a pseudo-terminal reports EIO once the child has closed it
                chunk = b""
            if not chunk:
                break
            sys.stderr.write(chunk.decode(errors="replace"))
            sys.stderr.flush()
            tail = (tail + chunk)[-8192:]
        os.close(reader)
        return process.wait(), tail.decode(errors="replace")


def bench(campaign_file, out, jobs=None, *, threads=None, fresh=False):
    """Runs a campaign into out/results.jsonl with the CLI's runner, resuming where an earlier
    call stopped; returns the path of results.jsonl. jobs: runs at once (None: automatic);
    threads: evaluation threads per run (None: automatic); fresh: discard earlier results.
    A failure raises UsageError or RunError with the CLI's message."""
    command = [_columba._cli_path(), "bench", os.fspath(campaign_file), "--out", os.fspath(out)]
    if jobs is not None:
        command += ["--jobs", str(jobs)]
    if threads is not None:
        command += ["--threads", str(threads)]
    if fresh:
        command.append("--fresh")
    code, tail = _forward_stderr(command)
    if code != 0:
        errors = [line for line in tail.splitlines() if line.startswith("columba: error: ")]
        message = errors[-1][len("columba: error: "):] if errors else tail.strip()
        raise (_columba.UsageError if code == 2 else _columba.RunError)(message)
    return pathlib.Path(out) / "results.jsonl"


def table(results, reference=None, as_frame=False):
    """`columba table`'s statistics of a campaign's results (a results.jsonl or the folder
    holding it): one dict per problem x pipeline with the runs, the cost's, the time's and the
    evaluations' mean, std, median, best and worst (cost_mean, ...), J / J_best, the rank-sum
    test's p against the reference pipeline and its Holm correction (p, p_holm). reference: a
    pipeline label (default: the first in the file). as_frame: a pandas DataFrame instead."""
    path = pathlib.Path(results)
    if path.is_dir():
        path = path / "results.jsonl"
    rows = _columba._table(os.fspath(path), reference or "")
    if not as_frame:
        return rows
    try:
        import pandas
    except ImportError as missing:
        raise ImportError("table(as_frame=True) needs pandas (Debian: python3-pandas)") from missing
    return pandas.DataFrame(rows)
