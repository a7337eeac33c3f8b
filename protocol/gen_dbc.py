#!/usr/bin/env python3
"""Writes protocol/vertebra.dbc: the Vertebra CAN message set in DBC form.

The node id is part of every identifier (see protocol/ids.hpp), so the DBC lists each per-module message once
per module, for modules 1..N (default 24) plus the plant. Layouts and constants mirror protocol/ids.hpp,
messages.hpp, service.hpp and units.hpp; tests/protocol/dbc_test.cpp checks the committed file against the
C++ codecs (identifiers, DLCs, start bits, lengths, scales, ranges) and the `protocol.dbc_up_to_date` test
runs this script with --check.

Usage:
  protocol/gen_dbc.py [--modules N] [-o FILE]      write the DBC (default: protocol/vertebra.dbc)
  protocol/gen_dbc.py --check [FILE]               exit 1 if FILE differs from what would be written

Standard library only (python3).
"""

import argparse
import difflib
import os
import re
import sys

# protocol/ids.hpp
FUNCTION = {
    "SYNC": 0x01,
    "REWARD": 0x02,
    "SENSOR": 0x03,
    "MOTOR": 0x04,
    "SAMPLE": 0x05,
    "SVC_REQ": 0x0C,
    "SVC_RESP": 0x0D,
    "STATUS": 0x1E,
}
NODE_BITS = 6
PLANT_NODE_ID = 62
MAX_MODULE_ID = 60
DEFAULT_MODULES = 24

# protocol/units.hpp
ANGLE = (0.0001, -3.1416, 3.1416, "rad")   # int16, 1e-4 rad, |raw| <= 31416
SPEED = (0.0001, -3.2767, 3.2767, "m/s")   # int16, 1e-4 m/s, |raw| <= 32767

# protocol/service.hpp
OPS = [(1, "read_param"), (2, "write_param"), (3, "read_rule_segment"), (4, "save_rules"), (5, "erase_rules")]
SERVICE_ERRORS = [
    (0, "ok"), (1, "unknown_op"), (2, "malformed_request"), (3, "unknown_param"), (4, "value_out_of_range"),
    (5, "read_only"), (6, "no_such_rule"), (7, "no_such_segment"), (8, "busy"), (9, "storage_failed"),
    (10, "not_permitted"),
]


def read_params():
    """The parameters (id, name) as protocol/service.hpp's kParams lists them, in its order: the one source of the
    parameter table, for the C++ codec and this file alike."""
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "service.hpp"), encoding="ascii") as f:
        text = f.read()
    enum = text[text.index("enum class ParamId"):]
    enum = enum[:enum.index("};")]
    ids = {m.group(1): int(m.group(2)) for m in re.finditer(r"\b(k\w+) = (\d+),", enum)}
    table = text[text.index("kParams = {{"):]
    table = table[:table.index("}};")]
    return [(ids[m.group(1)], m.group(2)) for m in re.finditer(r'\{ParamId::(k\w+), "(\w+)"', table)]


PARAMS = read_params()
RULE_RECORD_SEGMENTS = 5
# protocol/messages.hpp
NODE_STATES = [(0, "booting"), (1, "running"), (2, "learning_off"), (3, "error"), (4, "starting_up")]
STATUS_PAGES = [(0, "summary"), (1, "frame_errors"), (2, "learning_errors"), (3, "io_errors"), (4, "liveness"),
                (5, "role_and_joint"), (6, "lost_frames"), (7, "mended_frames")]
ABSENT_LEVEL = 255
MAX_LEVEL = 63
SAMPLE_MAX_LEVEL = 14
SAMPLE_NONE = 15


def can_id(function, node):
    return (function << NODE_BITS) | node


def module_name(j):
    return "Module%d" % j


class Signal:
    def __init__(self, name, start, length, signed=False, scale=1, offset=0, lo=None, hi=None, unit="",
                 mux="", comment=None, values=None):
        self.name, self.start, self.length, self.signed = name, start, length, signed
        self.scale, self.offset, self.unit, self.mux = scale, offset, unit, mux
        if lo is None:
            lo = -(1 << (length - 1)) if signed else 0
        if hi is None:
            hi = (1 << (length - 1)) - 1 if signed else (1 << length) - 1
        self.lo, self.hi = lo, hi
        self.comment, self.values = comment, values


def num(x):
    """Numbers as DBC tools print them: integers without a decimal point, others without trailing zeros."""
    if isinstance(x, int) or float(x).is_integer():
        return str(int(x))
    return ("%.10f" % x).rstrip("0")


def angle(name, start, mux="", comment=None, values=None):
    return Signal(name, start, 16, True, ANGLE[0], 0, ANGLE[1], ANGLE[2], ANGLE[3], mux, comment, values)


def cycle_signals():
    """SYNC, REWARD, SENSOR, MOTOR, SAMPLE: (name, function, DLC, comment, signals)."""
    return {
        "SYNC": (5, "Start of control cycle k (plant to all).", [
            Signal("cycle", 0, 32, comment="Cycle number k."),
            Signal("episode_start", 32, 1, comment="First cycle of an episode: forget cycle k-1."),
            Signal("learning_enabled", 33, 1, comment="Modules learn (else act on the rules they have)."),
        ]),
        "REWARD": (8, "Reward of a cycle (plant to all), sent after SYNC(k) for cycle k-1, with the reward of the "
                      "cycle before it again.", [
            Signal("rewarded_cycle", 0, 32, comment="The cycle whose outputs earned the reward."),
            Signal("reward", 32, 16, True, SPEED[0], 0, SPEED[1], SPEED[2], SPEED[3],
                   comment="Forward speed of the centre of mass over that period; raw -32768 is invalid."),
            Signal("previous_reward", 48, 16, True, SPEED[0], 0, SPEED[1], SPEED[2], SPEED[3],
                   comment="The reward of the cycle before, repeated for a node that lost its REWARD; raw -32768 = "
                           "none (the first cycle of an episode).", values=[(-32768, "none")]),
        ]),
        "SENSOR": (8, "Joint angles and goal bearing of module j at cycle k: sent by the plant in simulation, by "
                      "module j on a real robot.", [
            Signal("cycle_low", 0, 16, comment="Low 16 bits of the cycle the measurement belongs to."),
            angle("horizontal", 16, comment="Measured horizontal (yaw) angle."),
            angle("vertical", 32, comment="Measured vertical (pitch) angle."),
            angle("goal_bearing", 48, comment="Direction of the goal from the body's heading, counterclockwise; "
                                              "raw -32768 = no bearing.", values=[(-32768, "none")]),
        ]),
        "MOTOR": (7, "Joint targets decided by module j in cycle k.", [
            Signal("cycle_low", 0, 16, comment="Low 16 bits of the cycle."),
            angle("horizontal_target", 16, comment="Horizontal (yaw) position target."),
            angle("vertical_target", 32, comment="Vertical (pitch) position target."),
            Signal("limp", 48, 1, comment="Motors off; targets ignored."),
        ]),
        "SAMPLE": (8, "Output and quantized inputs of module j in cycle k, and its SAMPLE of cycle k-1 repeated: "
                      "peers' delayed input and pooled experience.", [
            Signal("cycle_low", 0, 16, comment="Low 16 bits of the cycle."),
            Signal("output", 16, 4, lo=0, hi=SAMPLE_MAX_LEVEL, comment="Output index."),
            Signal("previous_output", 20, 4, lo=0, hi=SAMPLE_NONE,
                   comment="Output index of cycle k-1, 15 = no previous sample.", values=[(SAMPLE_NONE, "none")]),
        ] + [
            Signal("input%d" % (k + 1), 24 + 4 * k, 4, lo=0, hi=SAMPLE_NONE,
                   comment="Quantized level of input %d (0..14), 15 = absent." % (k + 1),
                   values=[(SAMPLE_NONE, "absent")])
            for k in range(4)
        ] + [
            Signal("previous_input%d" % (k + 1), 40 + 4 * k, 4, lo=0, hi=SAMPLE_NONE,
                   comment="Quantized level of input %d in cycle k-1 (0..14), 15 = absent or no previous sample."
                   % (k + 1), values=[(SAMPLE_NONE, "absent")])
            for k in range(4)
        ] + [
            Signal("no_rule", 56, 1, comment="No rule applied: the output was drawn at random."),
            Signal("exploration", 57, 1, comment="Exploration: a random output despite a rule."),
            Signal("specific_rule", 58, 1, comment="The deciding rule was specific to this module."),
        ]),
    }


def status_signals():
    sig = [Signal("page", 0, 8, lo=0, hi=len(STATUS_PAGES) - 1, mux="M", comment="Page index.", values=STATUS_PAGES),
           Signal("state", 8, 8, lo=0, hi=4, mux="m0", values=NODE_STATES),
           Signal("common_rules", 16, 16, unit="rules", mux="m0", comment="Rules without P in the table."),
           Signal("specific_rules", 32, 16, unit="rules", mux="m0", comment="Rules with P = this module."),
           Signal("cycle_low", 48, 16, mux="m0", comment="Low 16 bits of the last SYNC seen.")]
    pages = {1: ["malformed_frames", "unknown_frames", "receive_overruns"],
             2: ["missing_rewards", "missing_samples", "table_overflows"],
             3: ["send_failures", "storage_errors", "late_frames"],
             4: ["peers_lost", "peers_back", "rewirings"],
             5: ["role_changes", "role_refusals", "joint_stalls"],
             6: ["implied_syncs", "missing_sensors", "estimated_phases"],
             7: ["mended_samples", "mended_rewards", "gapped_horizons"]}
    sig += [Signal("feeder_module", 8, 6, lo=1, hi=MAX_MODULE_ID, mux="m4",
                   comment="The module whose phase this one follows (its own id while it plays the head)."),
            Signal("plays_head", 15, 1, mux="m4", comment="Set while the module plays the head.")]
    for page, names in pages.items():
        for i, name in enumerate(names):
            sig.append(Signal(name, 16 + 16 * i, 16, mux="m%d" % page,
                              comment="Counter, saturates at 65535."))
    return sig


def request_signals():
    return [
        Signal("op", 0, 8, lo=1, hi=5, mux="M", values=OPS, comment="Operation; DLC 2, 6, 4, 1, 1 by op."),
        Signal("read_param_id", 8, 8, lo=1, hi=len(PARAMS), mux="m1", values=PARAMS),
        Signal("write_param_id", 8, 8, lo=1, hi=len(PARAMS), mux="m2", values=PARAMS),
        Signal("write_value", 16, 32, True, mux="m2", comment="In the parameter's unit, within its range."),
        Signal("rule_index", 8, 16, mux="m3"),
        Signal("segment", 24, 8, lo=0, hi=RULE_RECORD_SEGMENTS - 1, mux="m3"),
    ]


def response_signals():
    return [
        Signal("op", 0, 8, lo=1, hi=5, mux="M", values=OPS, comment="Operation echoed; DLC 7, 7, 8, 4, 4 by op."),
        Signal("status", 8, 8, lo=0, hi=len(SERVICE_ERRORS) - 1, values=SERVICE_ERRORS),
        Signal("read_param_id", 16, 8, lo=1, hi=len(PARAMS), mux="m1", values=PARAMS),
        Signal("read_value", 24, 32, True, mux="m1"),
        Signal("write_param_id", 16, 8, lo=1, hi=len(PARAMS), mux="m2", values=PARAMS),
        Signal("write_value", 24, 32, True, mux="m2", comment="The value in force after the write."),
        Signal("rule_index", 16, 16, mux="m3"),
        Signal("segment", 32, 7, lo=0, hi=RULE_RECORD_SEGMENTS - 1, mux="m3"),
        Signal("last_segment", 39, 1, mux="m3"),
        Signal("segment_data", 40, 24, mux="m3", comment="Bytes 3s..3s+2 of the 15-byte rule record."),
        Signal("saved_rules", 16, 16, unit="rules", mux="m4"),
        Signal("remaining_rules", 16, 16, unit="rules", mux="m5", comment="0 after a successful erase."),
    ]


class Message:
    def __init__(self, frame_id, name, dlc, sender, receivers, signals, comment, transmitters=None):
        self.frame_id, self.name, self.dlc, self.sender = frame_id, name, dlc, sender
        self.receivers, self.signals, self.comment = receivers, signals, comment
        self.transmitters = transmitters


def build(modules):
    if not 1 <= modules <= MAX_MODULE_ID:
        raise SystemExit("gen_dbc.py: --modules must be in 1..%d" % MAX_MODULE_ID)
    mods = [module_name(j) for j in range(1, modules + 1)]
    cyc = cycle_signals()
    messages = []
    for kind in ("SYNC", "REWARD"):
        dlc, comment, sig = cyc[kind]
        messages.append(Message(can_id(FUNCTION[kind], PLANT_NODE_ID), kind, dlc, "Plant", mods, sig, comment))
    for j in range(1, modules + 1):
        me = module_name(j)
        others = [m for m in mods if m != me]
        dlc, comment, sig = cyc["SENSOR"]
        messages.append(Message(can_id(FUNCTION["SENSOR"], j), "SENSOR_M%d" % j, dlc, "Plant", mods, sig,
                                comment, transmitters=["Plant", me]))
        dlc, comment, sig = cyc["MOTOR"]
        messages.append(Message(can_id(FUNCTION["MOTOR"], j), "MOTOR_M%d" % j, dlc, me, ["Plant"], sig, comment))
        dlc, comment, sig = cyc["SAMPLE"]
        messages.append(Message(can_id(FUNCTION["SAMPLE"], j), "SAMPLE_M%d" % j, dlc, me, others + ["Plant"], sig,
                                comment))
        messages.append(Message(can_id(FUNCTION["SVC_REQ"], j), "SVC_REQ_M%d" % j, 6, "Tool", [me],
                                request_signals(), "Service request to module j (DLC by op, at most 6)."))
        messages.append(Message(can_id(FUNCTION["SVC_RESP"], j), "SVC_RESP_M%d" % j, 8, me, ["Tool"],
                                response_signals(), "Service response from module j (DLC by op, at most 8)."))
        messages.append(Message(can_id(FUNCTION["STATUS"], j), "STATUS_M%d" % j, 8, me, ["Plant", "Tool"],
                                status_signals(), "Heartbeat of module j, one page per frame."))
    messages.sort(key=lambda m: m.frame_id)
    return mods, messages


def render(modules):
    mods, messages = build(modules)
    out = []
    w = out.append
    w('VERSION "vertebra-protocol-1"')
    w("")
    w("NS_ :")
    for ns in ("NS_DESC_", "CM_", "BA_DEF_", "BA_", "VAL_", "BA_DEF_DEF_", "BO_TX_BU_"):
        w("\t" + ns)
    w("")
    w("BS_:")
    w("")
    w("BU_: Plant Tool " + " ".join(mods))
    w("")
    for m in messages:
        w("BO_ %d %s: %d %s" % (m.frame_id, m.name, m.dlc, m.sender))
        for s in m.signals:
            mux = (" " + s.mux) if s.mux else ""
            w(' SG_ %s%s : %d|%d@1%s (%s,%s) [%s|%s] "%s" %s' % (
                s.name, mux, s.start, s.length, "-" if s.signed else "+", num(s.scale), num(s.offset),
                num(s.lo), num(s.hi), s.unit, ",".join(m.receivers)))
        w("")
    for m in messages:
        if m.transmitters:
            w("BO_TX_BU_ %d : %s;" % (m.frame_id, ",".join(m.transmitters)))
    w("")
    w('CM_ "Vertebra CAN message set, generated by protocol/gen_dbc.py for modules 1..%d. '
      'Identifier = function << 6 | node id; plant node id %d. See docs/protocol.md.";' % (modules, PLANT_NODE_ID))
    w('CM_ BU_ Plant "The simulator (or the reward-measuring node): SYNC, REWARD, SENSOR in simulation.";')
    w('CM_ BU_ Tool "A service client: parameters, rule table transfer, save and erase.";')
    for m in messages:
        w('CM_ BO_ %d "%s";' % (m.frame_id, m.comment))
        for s in m.signals:
            if s.comment:
                w('CM_ SG_ %d %s "%s";' % (m.frame_id, s.name, s.comment))
    w("")
    w('BA_DEF_  "BusType" STRING ;')
    w('BA_DEF_  "ProtocolVersion" INT 0 255;')
    w('BA_DEF_DEF_  "BusType" "CAN";')
    w('BA_DEF_DEF_  "ProtocolVersion" 1;')
    w('BA_ "BusType" "CAN";')
    w('BA_ "ProtocolVersion" 1;')
    w("")
    for m in messages:
        for s in m.signals:
            if s.values:
                w("VAL_ %d %s %s ;" % (m.frame_id, s.name, " ".join('%d "%s"' % v for v in s.values)))
    return "\n".join(out) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    default = os.path.join(here, "vertebra.dbc")
    parser = argparse.ArgumentParser(description="Generate the Vertebra DBC file.")
    parser.add_argument("--modules", type=int, default=DEFAULT_MODULES, help="modules 1..N (default 24)")
    parser.add_argument("-o", "--output", default=default, help="output file (default protocol/vertebra.dbc)")
    parser.add_argument("--check", nargs="?", const=default, metavar="FILE",
                        help="compare FILE with the generated text instead of writing")
    args = parser.parse_args()
    text = render(args.modules)
    if args.check:
        try:
            with open(args.check, encoding="ascii") as f:
                current = f.read()
        except OSError as e:
            print("gen_dbc.py: cannot read %s: %s" % (args.check, e.strerror), file=sys.stderr)
            return 1
        if current != text:
            diff = difflib.unified_diff(current.splitlines(), text.splitlines(), args.check, "generated",
                                        lineterm="", n=1)
            print("gen_dbc.py: %s is out of date; run protocol/gen_dbc.py. First differences:" % args.check,
                  file=sys.stderr)
            for i, line in enumerate(diff):
                if i >= 20:
                    break
                print(line, file=sys.stderr)
            return 1
        return 0
    with open(args.output, "w", encoding="ascii") as f:
        f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
