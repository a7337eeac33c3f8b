#!/usr/bin/env python3
"""sim.config_keys_documented: every key the robot-file readers accept (sim_host/robot_config.cpp,
sim_host/lockstep/profile_config.cpp: each TableReader call names its key) has a row in the key tables of
docs/simulator.md or docs/learning.md, written `table.key` or `key`.

    config_keys_documented.py SOURCE_DIR
"""
import os
import re
import sys

READERS = ["sim_host/robot_config.cpp", "sim_host/lockstep/profile_config.cpp"]
DOCS = ["docs/simulator.md", "docs/learning.md"]


def main():
    root = sys.argv[1]
    keys = set()
    for reader in READERS:
        text = open(os.path.join(root, reader)).read()
        keys |= set(re.findall(r'\bt\.(?:number|integer|choice|boolean|name|table|table_array)\("([a-z0-9_]+)"', text))
    if len(keys) < 40:
        print(f"only {len(keys)} keys found in {', '.join(READERS)}: has the reader changed its form?")
        return 1
    rows = "\n".join(line for doc in DOCS for line in open(os.path.join(root, doc)).read().splitlines()
                     if line.startswith("| `"))
    missing = sorted(k for k in keys if not re.search(r"`(?:[a-z]+\.)?" + re.escape(k) + "`", rows))
    if missing:
        print("keys the readers accept but no key table documents: " + ", ".join(missing))
        return 1
    print(f"{len(keys)} keys, each in a key table of {' or '.join(DOCS)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
