#!/usr/bin/env python3
"""Runs the bad-input corpus (corpus.py) against a `jist` program.

    run_corpus.py JIST [--jobs N] [--filter TEXT] [--timeout S] [--list]

Exits 0 when every case passes, 1 otherwise, printing each failure with the program's stderr.
A case that runs past --timeout counts as a hang. Sanitizer builds are run the same way: a
report on stderr ("ERROR: AddressSanitizer", "runtime error:") fails the case.
"""

import argparse
import concurrent.futures
import os
import pathlib
import subprocess
import sys
import tempfile

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import corpus  # noqa: E402

SANITIZER_WORDS = ("ERROR: AddressSanitizer", "ERROR: LeakSanitizer", "runtime error:",
                   "WARNING: ThreadSanitizer", "internal error at")


def substitute(text, d):
    return text.replace("{d}", d).replace("{repo}", str(corpus.REPO))


def run_case(case, jist, timeout, cache_dir):
    with tempfile.TemporaryDirectory(prefix="jist_bad_input_") as d:
        kept = {}
        for name, content in case.files.items():
            path = pathlib.Path(d, name)
            path.parent.mkdir(parents=True, exist_ok=True)
            data = content.encode() if isinstance(content, str) else content
            path.write_bytes(data)
            if name in case.keep:
                kept[name] = data
        args = [jist] + [substitute(a, d) for a in case.args]
        env = dict(os.environ, JIST_CACHE_DIR=cache_dir)
        try:
            done = subprocess.run(args, cwd=d, env=env, stdin=subprocess.DEVNULL,
                                  capture_output=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            return f"hang: still running after {timeout} s"
        stderr = done.stderr.decode(errors="replace")
        problems = []
        if done.returncode != case.code:
            problems.append(f"exit {done.returncode}, expected {case.code}")
        for phrase in case.expect:
            # A tuple: any one of its phrases.
            options = [substitute(p, d) for p in (phrase if isinstance(phrase, tuple) else (phrase,))]
            if not any(p in stderr for p in options):
                problems.append(f"stderr lacks {' or '.join(map(repr, options))}")
        for word in SANITIZER_WORDS:
            if word in stderr:
                problems.append(f"stderr reports {word!r}")
        for name, data in kept.items():
            path = pathlib.Path(d, name)
            if not path.exists() or path.read_bytes() != data:
                problems.append(f"{name} was changed or removed")
        for name in case.absent:
            if pathlib.Path(d, name).exists():
                problems.append(f"{name} was written")
        if problems:
            return "; ".join(problems) + "\n      stderr: " + stderr.strip()[-1500:].replace(
                "\n", "\n              ")
        return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("jist", help="the jist program to run")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--filter", default="", help="only cases whose name contains this")
    parser.add_argument("--timeout", type=float, default=120,
                        help="seconds a case may run before it counts as a hang")
    parser.add_argument("--list", action="store_true", help="list the cases and stop")
    options = parser.parse_args()
    cases = [c for c in corpus.cases() if options.filter in c.name]
    if options.list:
        for c in cases:
            print(c.name)
        return 0
    jist = str(pathlib.Path(options.jist).resolve())
    failures = 0
    with tempfile.TemporaryDirectory(prefix="jist_bad_input_cache_") as cache_dir:
        with concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
            results = pool.map(lambda c: (c, run_case(c, jist, options.timeout, cache_dir)), cases)
            for case, problem in results:
                if problem:
                    failures += 1
                    print(f"FAIL {case.name}: {problem}")
    print(f"bad-input corpus: {len(cases) - failures} of {len(cases)} cases pass")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
