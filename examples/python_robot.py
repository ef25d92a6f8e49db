#!/usr/bin/env python3
"""A minimal robot for steward, written from docs/protocol.md alone.

It speaks the protocol with the eclipse-zenoh package (pip install eclipse-zenoh==1.10.0)
and pretends to do every action of the serve-drink domain at once: it keeps track of
where it is, what its gripper holds and what is in its basket, answers "where is X?"
with a fixed sentence, and sends a percept with every result.

    python3 examples/python_robot.py --connect tcp/127.0.0.1:7447
    python3 examples/python_robot.py --listen tcp/127.0.0.1:7447 --prefix steward/robot1

It runs until its standard input ends, or until it is interrupted.
"""

import argparse
import json
import math
import queue
import sys
import threading
import time

try:
    import zenoh
except ImportError:
    sys.exit("python_robot: the zenoh package is missing: pip install eclipse-zenoh==1.10.0")

VERSION = 1


class Robot:
    """The robot's body, as this toy knows it."""

    def __init__(self, answer):
        self.place = "livingroom1"
        self.x, self.y, self.theta = 4.5, 6.0, 0.0
        self.lifter = None  # a plane symbol, once set
        self.lifter_height = 0.0
        self.holding = None  # steward's symbol of what the gripper holds
        self.lifted = False
        self.basket = []  # steward's symbols of what is in the basket
        self.answer = answer
        self.clock = 0.0

    def percept(self, seen=()):
        """A percept body (without "v"): base, camera and gripper poses, and what is seen."""
        half = self.theta / 2.0
        yaw = [0.0, 0.0, math.sin(half), math.cos(half)]
        camera_z = self.lifter_height + 0.45 if self.lifter else 1.1
        return {
            "time": self.clock,
            "moving": False,
            "base": {"x": self.x, "y": self.y, "theta": self.theta},
            "camera": {"position": [self.x, self.y, camera_z], "orientation": yaw},
            "gripper": {"position": [self.x + 0.4, self.y, camera_z - 0.4], "orientation": yaw},
            "objects": [
                {"label": kind, "position": [0.6, 0.0, -0.4], "confidence": 0.9} for kind in seen
            ],
            "planes": [{"centre": [0.7, 0.0, -0.45], "height": self.lifter_height}] if self.lifter else [],
            "hand": {"closed": self.holding is not None, "pressure": 2.5 if self.holding else 0.0},
            "basket": len(self.basket),
            "place": self.place,
        }

    def act(self, msg, say):
        """Does the action of a request: (outcome, reason, percept body, heard text or None)."""
        action = msg.get("action") or {}
        name, args = action.get("name"), action.get("args") or []
        target = msg.get("target") or {}
        kind = target.get("kind")
        self.clock += 1.0
        heard = None
        seen = ()
        if name == "moveto" and len(args) == 1:
            if self.holding is not None:
                return "failed", "the gripper holds something: put it in the basket first", self.percept(), None
            self.place = args[0]
            self.x += 1.0
        elif name == "askorder" and len(args) == 1:
            if self.place != args[0]:
                return "failed", f"{args[0]} is not here", self.percept(), None
            say(msg.get("say") or "What can I do for you?", args[0])
        elif name == "askobjloc" and len(args) == 2:
            if self.place != args[1]:
                return "failed", f"{args[1]} is not here", self.percept(), None
            say(msg.get("say") or f"Where is the {kind}?", args[1])
            heard = self.answer
        elif name == "detplane" and len(args) == 1:
            pass
        elif name == "setlifterheight" and len(args) == 1:
            self.lifter, self.lifter_height = args[0], 0.75
        elif name == "checkdistance" and len(args) == 1:
            if self.lifter is None:
                return "failed", "the lifter is not set to a plane", self.percept(), None
            seen = (kind,) if kind else ()
        elif name in ("adjustpose", "adjustgotopose") and len(args) == 1:
            seen = (kind,) if kind else ()
        elif name == "fetch" and len(args) == 1:
            if self.holding is not None:
                return "failed", "the gripper already holds something", self.percept(), None
            self.holding = args[0]
        elif name == "liftup" and not args:
            if self.holding is None:
                return "failed", "there is nothing in the gripper to lift", self.percept(), None
            self.lifted = True
        elif name == "stepback" and not args:
            self.x -= 0.25
        elif name == "putinbasket" and len(args) == 1:
            if self.holding is None:
                return "failed", "there is nothing in the gripper", self.percept(), None
            self.basket.append(args[0])
            self.holding, self.lifted = None, False
        elif name == "putdown" and len(args) == 1:
            if args[0] not in self.basket:
                return "failed", f"{args[0]} is not in the basket", self.percept(), None
            self.basket.remove(args[0])
        elif name == "handover" and len(args) == 2:
            if self.place != args[1]:
                return "failed", f"{args[1]} is not here", self.percept(), None
            if args[0] not in self.basket:
                return "failed", "the basket is empty" if not self.basket else f"{args[0]} is not in the basket", self.percept(), None
            self.basket.remove(args[0])
        else:
            return "failed", f"this robot cannot '{name}' with {len(args)} argument(s)", self.percept(), None
        return "succeeded", None, self.percept(seen), heard


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--connect", action="append", default=[], metavar="EP")
    parser.add_argument("--listen", action="append", default=[], metavar="EP")
    parser.add_argument("--mode", default="peer", choices=["peer", "client"])
    parser.add_argument("--prefix", default="steward/robot1")
    parser.add_argument("--answer", default="on the dining table", help="what people answer to 'where is X?'")
    opts = parser.parse_args()
    p = opts.prefix

    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(opts.mode))
    conf.insert_json5("connect/endpoints", json.dumps(opts.connect))
    conf.insert_json5("listen/endpoints", json.dumps(opts.listen))
    conf.insert_json5("scouting/multicast/enabled", "false")
    session = zenoh.open(conf)

    results = session.declare_publisher(f"{p}/action/result")
    percepts = session.declare_publisher(f"{p}/percept")
    heard = session.declare_publisher(f"{p}/speech/heard")

    def put(publisher, message):
        # A put before steward's subscriber is known is lost: give it a moment.
        deadline = time.monotonic() + 1.0
        while not publisher.matching_status.matching and time.monotonic() < deadline:
            time.sleep(0.002)
        publisher.put(json.dumps(message))

    def say(text, to):
        print(f"python_robot says to {to}: {text}", file=sys.stderr)

    # Requests are done one at a time, in order, by one worker; cancels mark ids.
    work = queue.Queue()
    cancelled = set()
    lock = threading.Lock()

    def on_request(sample):
        work.put(sample.payload.to_bytes())

    def on_cancel(sample):
        try:
            msg = json.loads(sample.payload.to_string())
            with lock:
                cancelled.add(int(msg["id"]))
        except (ValueError, KeyError, TypeError):
            print("python_robot: an unreadable cancel, ignored", file=sys.stderr)

    def on_say(sample):
        try:
            msg = json.loads(sample.payload.to_string())
            say(msg.get("text", ""), msg.get("to"))
        except ValueError:
            print("python_robot: unreadable speech, ignored", file=sys.stderr)

    robot = Robot(opts.answer)

    # Whoever starts to listen (steward connecting, or coming back after the network
    # dropped) hears at once where the robot stands and what it holds.
    def on_matching(status):
        if status.matching:
            percepts.put(json.dumps(dict(robot.percept(), v=VERSION)))

    matching = percepts.declare_matching_listener(on_matching)

    def worker():
        while True:
            payload = work.get()
            if payload is None:
                return
            try:
                msg = json.loads(payload.decode("utf-8"))
                if not isinstance(msg, dict) or "id" not in msg:
                    raise ValueError("no id")
            except ValueError as e:
                print(f"python_robot: an unreadable request ({e}), ignored", file=sys.stderr)
                continue
            rid = msg["id"]
            if msg.get("v") != VERSION:
                put(results, {"v": VERSION, "id": rid, "outcome": "failed", "reason": f"this robot speaks version {VERSION}"})
                continue
            with lock:
                stop = rid in cancelled
                cancelled.discard(rid)
            if stop:
                put(results, {"v": VERSION, "id": rid, "outcome": "cancelled", "place": robot.place})
                continue
            outcome, reason, percept, answer = robot.act(msg, say)
            put(percepts, dict(percept, v=VERSION))
            if answer is not None:
                speaker = (msg["action"].get("args") or [None, None])[1]
                put(heard, {"v": VERSION, "speaker": speaker, "text": answer})
            result = {"v": VERSION, "id": rid, "outcome": outcome, "place": robot.place, "percept": percept}
            if reason:
                result["reason"] = reason
            put(results, result)

    thread = threading.Thread(target=worker, daemon=True)
    thread.start()

    # Subscribers first, the liveliness token last: once steward sees it, it may send.
    subscribers = [
        session.declare_subscriber(f"{p}/action/request", on_request),
        session.declare_subscriber(f"{p}/action/cancel", on_cancel),
        session.declare_subscriber(f"{p}/speech/say", on_say),
    ]
    token = session.liveliness().declare_token(f"{p}/alive")
    print(f"python_robot: ready under '{p}'", flush=True)

    try:
        for _ in sys.stdin:
            pass
    except KeyboardInterrupt:
        pass
    work.put(None)
    thread.join(timeout=2.0)
    token.undeclare()
    matching.undeclare()
    for s in subscribers:
        s.undeclare()
    session.close()


if __name__ == "__main__":
    main()
