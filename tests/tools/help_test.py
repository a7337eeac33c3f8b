#!/usr/bin/env python3
"""tools.help: every executable under tools/ answers --help with exit status 0 and a usage text, gives each
option it lists a description, and installs, builds or runs nothing to do so: the programs such work would
call (apt-get, sudo, dpkg-query, cmake, ctest, ninja, qemu-system-arm, linux.uml, unshare) come first on PATH
as stubs that record the call and fail.

    help_test.py SOURCE_DIR
"""
import os
import re
import stat
import subprocess
import sys
import tempfile

STUBBED = ["apt-get", "sudo", "dpkg-query", "cmake", "ctest", "ninja", "qemu-system-arm", "linux.uml", "unshare"]


def tools(root):
    found = []
    for dirpath, _, files in os.walk(os.path.join(root, "tools")):
        for name in files:
            path = os.path.join(dirpath, name)
            if os.stat(path).st_mode & stat.S_IXUSR:
                found.append(path)
    return sorted(found)


def undescribed_options(text):
    """Option lines ("  --name ARG") with no description on the line or indented below it."""
    lines = text.splitlines()
    bad = []
    for i, line in enumerate(lines):
        m = re.match(r"^( {1,4})(-{1,2}[A-Za-z][^ ]*(?:(?:, | )[^ ]+)*)(.*)$", line)
        if not m or line.lstrip().startswith("--)"):
            continue
        rest = m.group(3)
        if rest.strip():
            continue
        following = lines[i + 1] if i + 1 < len(lines) else ""
        if len(following) - len(following.lstrip()) <= len(m.group(1)) or not following.strip():
            bad.append(line.strip())
    return bad


def main():
    root = os.path.realpath(sys.argv[1])
    failures = []
    with tempfile.TemporaryDirectory() as stubs:
        calls = os.path.join(stubs, "calls")
        for name in STUBBED:
            with open(os.path.join(stubs, name), "w") as f:
                f.write(f'#!/bin/sh\necho "{name} $*" >> "{calls}"\nexit 97\n')
            os.chmod(os.path.join(stubs, name), 0o755)
        env = dict(os.environ, PATH=stubs + os.pathsep + os.environ.get("PATH", ""))
        for tool in tools(root):
            rel = os.path.relpath(tool, root)
            if os.path.exists(calls):
                os.remove(calls)
            done = subprocess.run([tool, "--help"], cwd=root, env=env, capture_output=True, text=True, timeout=60)
            text = done.stdout + done.stderr
            problems = []
            if done.returncode != 0:
                problems.append(f"exit status {done.returncode}")
            if "usage" not in text.lower():
                problems.append("no usage line")
            if os.path.exists(calls):
                problems.append("called " + open(calls).read().strip().replace("\n", "; "))
            undescribed = undescribed_options(text)
            if undescribed:
                problems.append("options without a description: " + ", ".join(undescribed))
            status = "ok" if not problems else "FAILED: " + "; ".join(problems)
            print(f"{rel} --help: {status}")
            if problems:
                failures.append(rel)
                print(text)
    if failures:
        print("tools.help: failed for " + ", ".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
