#!/usr/bin/env python3
"""A toy robot for steward, written from docs/protocol.md alone (protocol version 3).

It speaks the protocol with the eclipse-zenoh package (pip install eclipse-zenoh==1.10.0)
and pretends to do every action of the serve-drink laws and of the GPSR laws at once. It
keeps track of where it is, what its gripper holds and what is in its basket; it has
people of its own (where they are, how they look, their names, its tracks of them) and
things on furniture; people answer "where is X?" with a fixed sentence, and ask a fixed
question when invited to. It sends a percept with every result, and progress every
two seconds while an action lasts (waiting for a person's question, say).

    python3 examples/python_robot.py --connect tcp/127.0.0.1:7447   # steward chat --listen ...
    python3 examples/python_robot.py --listen tcp/127.0.0.1:7447    # steward chat --connect ...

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

VERSION = 3
READS = (1, 2, 3)

# While an action lasts, progress goes out this often (seconds), saying it needs this
# much longer: steward then waits past the deadline of the action's kind.
PROGRESS_EVERY = 2.0
PROGRESS_LEFT = 10.0

# The robot's people: its track of each, the name they give, where they are (a site,
# and the room it is in), and how they look in the laws' words. `alice` and `bob` are
# people of the paper's home; the guest is someone the robot has never met.
PEOPLE = [
    {"track": "t1", "name": "alice", "site": "livingroom1", "room": "livingroom1",
     "gesture": "waving", "posture": "sitting", "clothes": [["blue", "tshirt"]]},
    {"track": "t2", "name": "bob", "site": "kitchen1", "room": "kitchen1",
     "gesture": None, "posture": "standing", "clothes": [["red", "sweater"]]},
    {"track": "t3", "name": "Robin", "site": "livingroom1", "room": "livingroom1",
     "gesture": "raisingleft", "posture": "standing", "clothes": [["white", "shirt"]]},
]

# What stands on each placement, by kind, for `survey`.
THINGS = {"diningtable1": ["pepsi", "coke", "coke"], "sidetable1": ["water"]}

QUESTION = "what is the capital of the netherlands"


class Failed(Exception):
    """An action that cannot be done, with the reason a person reads."""


class Robot:
    """The robot's body and its little world, as this toy knows them."""

    def __init__(self, answer, say, hear, listen):
        self.place = "livingroom1"
        self.x, self.y, self.theta = 4.5, 6.0, 0.0
        self.lifter = None  # a plane symbol, once set
        self.lifter_height = 0.0
        self.holding = None  # steward's symbol of what the gripper holds
        self.lifted = False
        self.basket = []  # steward's symbols of what is in the basket
        self.stepped_back = False
        self.handed = []  # every handover: (thing, person)
        self.running = None  # the id of the action being done
        self.facing = None  # the track of the person in front of the robot
        self.people = [dict(p) for p in PEOPLE]
        self.answer = answer
        self.clock = 0.0
        self.say = say  # say(text, to): speak
        self.hear = hear  # hear(speaker, text): pass on what a person said
        self.listen = listen  # listen(to, seconds): what steward says to `to`, or None
        self.told = []  # (person, sentence, reported value), for whoever asks
        self.sighted = ((), ())  # the kinds and the people the current action shows
        self.met = None  # whom the current action met

    # -- what the robot senses ------------------------------------------------------

    def state(self):
        """The robot's account of itself, for the robot/state query (without "v")."""
        return {
            "time": self.clock,
            "place": self.place,
            "base": {"x": self.x, "y": self.y, "theta": self.theta},
            "lifter": self.lifter,
            "lifted": self.lifted,
            "stepped_back": self.stepped_back,
            "holding": {"thing": self.holding} if self.holding is not None else None,
            "basket": [{"thing": t} for t in self.basket],
            "handed": [{"thing": t, "person": p} for t, p in self.handed],
            "running": self.running,
        }

    def percept(self, seen=(), people=()):
        """A percept body (without "v"): base, camera and gripper poses, what is seen."""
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
                {"label": kind, "position": [0.6, 0.1 * i, -0.4], "confidence": 0.9}
                for i, kind in enumerate(seen)
            ],
            "planes": [{"centre": [0.7, 0.0, -0.45], "height": self.lifter_height}] if self.lifter else [],
            "people": [self.seen_person(p, i) for i, p in enumerate(people)],
            "hand": {"closed": self.holding is not None, "pressure": 2.5 if self.holding else 0.0},
            "basket": len(self.basket),
            "place": self.place,
        }

    @staticmethod
    def seen_person(p, i):
        """A person as the camera sees them: no name, which cannot be seen."""
        seen = {"track": p["track"], "position": [2.0, 0.8 * i - 0.4, 0.0], "confidence": 0.95,
                "clothes": [{"colour": c, "garment": g} for c, g in p["clothes"]]}
        for look in ("gesture", "posture"):
            if p[look]:
                seen[look] = p[look]
        return seen

    # -- whom the robot deals with --------------------------------------------------

    def person(self, symbol, tracks):
        """The person steward calls `symbol`: by the track it gave, else by name."""
        track = tracks.get(symbol)
        if track is not None:
            found = [p for p in self.people if p["track"] == track]
            if not found:
                raise Failed(f"I have no track {track} (of {symbol})")
            return found[0]
        found = [p for p in self.people if p["name"] == symbol]
        return found[0] if found else None

    def in_front(self, symbol, tracks):
        """The person `symbol`, who must be in front of the robot."""
        if self.place != symbol:
            raise Failed(f"{symbol} is not here")
        p = self.person(symbol, tracks)
        if p is None or p["track"] != self.facing:
            raise Failed(f"{symbol} is not in front of me")
        return p

    # -- the actions ----------------------------------------------------------------

    def act(self, msg):
        """Does the action of a request: (outcome, reason, percept body, met or None)."""
        action = msg.get("action") or {}
        name, args = action.get("name"), action.get("args") or []
        handler = ACTIONS.get((name, len(args)))
        self.clock += 1.0
        self.sighted = ((), ())
        self.met = None
        if handler is None:
            return "failed", f"this robot cannot '{name}' with {len(args)} argument(s)", self.percept(), None
        try:
            handler(self, msg, *args)
        except Failed as why:
            return "failed", str(why), self.percept(), None
        return "succeeded", None, self.percept(*self.sighted), self.met

    def kind(self, msg):
        return (msg.get("target") or {}).get("kind")

    def moveto(self, msg, where):
        if self.holding is not None:
            raise Failed("the gripper holds something: put it in the basket first")
        p = self.person(where, msg.get("tracks") or {})
        self.place, self.facing = where, p["track"] if p else None
        self.stepped_back = False
        self.x += 1.0
        if p is not None:
            self.sighted = ((), (p,))

    def askorder(self, msg, who):
        if self.place != who:
            raise Failed(f"{who} is not here")
        self.say(msg.get("say") or "What can I do for you?", who)

    def askobjloc(self, msg, thing, who):
        if self.place != who:
            raise Failed(f"{who} is not here")
        self.say(msg.get("say") or f"Where is the {self.kind(msg)}?", who)
        self.hear(who, self.answer)

    def detplane(self, msg, plane):
        pass

    def setlifterheight(self, msg, plane):
        self.lifter, self.lifter_height = plane, 0.75

    def checkdistance(self, msg, thing):
        if self.lifter is None:
            raise Failed("the lifter is not set to a plane")
        self.sighted = ((self.kind(msg),) if self.kind(msg) else (), ())

    def adjustpose(self, msg, thing):
        self.sighted = ((self.kind(msg),) if self.kind(msg) else (), ())

    adjustgotopose = adjustpose

    def fetch(self, msg, thing):
        if self.holding is not None:
            raise Failed("the gripper already holds something")
        self.holding = thing

    def liftup(self, msg):
        if self.holding is None:
            raise Failed("there is nothing in the gripper to lift")
        self.lifted = True

    def stepback(self, msg):
        self.x -= 0.25
        self.stepped_back = True

    def putinbasket(self, msg, thing):
        if self.holding is None:
            raise Failed("there is nothing in the gripper")
        self.basket.append(thing)
        self.holding, self.lifted = None, False

    def putdown(self, msg, thing):
        if thing not in self.basket:
            raise Failed(f"{thing} is not in the basket")
        self.basket.remove(thing)

    def handover(self, msg, thing, who):
        if self.place != who:
            raise Failed(f"{who} is not here")
        if thing not in self.basket:
            raise Failed("the basket is empty" if not self.basket else f"{thing} is not in the basket")
        self.basket.remove(thing)
        self.handed.append((thing, who))

    # GPSR: finding people.

    def lookforpeople(self, msg, site):
        if self.place != site:
            raise Failed(f"the robot is not at {site}")
        self.sighted = ((), [p for p in self.people if site in (p["site"], p["room"])])

    def survey(self, msg, furniture):
        if self.place != furniture:
            raise Failed(f"the robot is not at {furniture}")
        if self.lifter is None:
            raise Failed("the lifter is not set to a plane of it: set its height first")
        self.sighted = (THINGS.get(furniture, []), ())

    def meet(self, msg, who):
        here = [p for p in self.people if p["name"] == who and self.place in (p["site"], p["room"])]
        if not here:
            raise Failed(f"nobody answered to {who} here")
        self.place, self.facing = who, here[0]["track"]
        self.met = {"track": here[0]["track"], "person": who}
        self.sighted = ((), here)

    def askname(self, msg, who):
        if self.place != who:
            raise Failed(f"{who} is not here")
        p = self.person(who, msg.get("tracks") or {})
        if p is None:
            p = next((q for q in self.people if q["track"] == self.facing), None)
        if p is None:
            raise Failed("nobody is in front of me")
        self.say(msg.get("say") or "What is your name?", who)
        self.met = {"track": p["track"], "person": p["name"]}

    # GPSR: talking to the person in front.

    def tell(self, msg, who, *rest):
        self.in_front(who, msg.get("tracks") or {})
        text = msg.get("say")
        if not text:
            raise Failed("steward gave me nothing to say")
        self.say(text, who)
        self.told.append((who, text, msg.get("report")))

    def answerquestion(self, msg, who):
        self.in_front(who, msg.get("tracks") or {})
        self.say(msg.get("say") or "What is your question?", who)
        self.hear(who, QUESTION)
        answer = self.listen(who, 10.0)
        if answer is None:
            raise Failed(f"nobody answered {who}'s question")
        self.told.append((who, answer, None))

    # GPSR: going with people.

    def follow(self, msg, who, site):
        p = self.in_front(who, msg.get("tracks") or {})
        if site == "none":
            # The person walks where they like and says "stop": the follow ends there.
            site = "kitchen1" if p["site"] != "kitchen1" else "livingroom1"
            p["site"] = p["room"] = site
            self.hear(who, "stop")
        else:
            p["site"] = p["room"] = site
        self.x += 1.0

    def guide(self, msg, who, site):
        p = self.in_front(who, msg.get("tracks") or {})
        p["site"] = p["room"] = site
        self.x += 1.0


# The actions by name and number of arguments.
ACTIONS = {
    ("moveto", 1): Robot.moveto,
    ("askorder", 1): Robot.askorder,
    ("askobjloc", 2): Robot.askobjloc,
    ("detplane", 1): Robot.detplane,
    ("setlifterheight", 1): Robot.setlifterheight,
    ("checkdistance", 1): Robot.checkdistance,
    ("adjustpose", 1): Robot.adjustpose,
    ("adjustgotopose", 1): Robot.adjustgotopose,
    ("fetch", 1): Robot.fetch,
    ("liftup", 0): Robot.liftup,
    ("stepback", 0): Robot.stepback,
    ("putinbasket", 1): Robot.putinbasket,
    ("putdown", 1): Robot.putdown,
    ("handover", 2): Robot.handover,
    ("lookforpeople", 1): Robot.lookforpeople,
    ("survey", 1): Robot.survey,
    ("meet", 1): Robot.meet,
    ("askname", 1): Robot.askname,
    ("greet", 1): Robot.tell,
    ("say", 2): Robot.tell,
    ("tellinfo", 3): Robot.tell,
    ("tellcount", 3): Robot.tell,
    ("tellpeoplecount", 3): Robot.tell,
    ("tellextreme", 4): Robot.tell,
    ("answerquestion", 1): Robot.answerquestion,
    ("follow", 2): Robot.follow,
    ("guide", 2): Robot.guide,
    # This robot's arm never sticks: a person asked to free it has nothing to do.
    ("askhelp", 1): Robot.tell,
}


def open_session(opts):
    """A Zenoh session as the protocol page sets it: explicit endpoints, no scouting."""
    conf = zenoh.Config()
    conf.insert_json5("mode", json.dumps(opts.mode))
    conf.insert_json5("connect/endpoints", json.dumps(opts.connect))
    conf.insert_json5("listen/endpoints", json.dumps(opts.listen))
    conf.insert_json5("scouting/multicast/enabled", "false")
    return zenoh.open(conf)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--connect", action="append", default=[], metavar="EP")
    parser.add_argument("--listen", action="append", default=[], metavar="EP")
    parser.add_argument("--mode", default="peer", choices=["peer", "client"])
    parser.add_argument("--prefix", default="steward/robot1")
    parser.add_argument("--answer", default="on the dining table", help="what people answer to 'where is X?'")
    opts = parser.parse_args()
    p = opts.prefix
    session = open_session(opts)

    # Results, progress and speech must arrive: they wait when the network is busy.
    # Percepts may be dropped: a newer one says the same.
    block, drop = zenoh.CongestionControl.BLOCK, zenoh.CongestionControl.DROP
    results = session.declare_publisher(f"{p}/action/result", congestion_control=block)
    progress = session.declare_publisher(f"{p}/action/progress", congestion_control=block)
    percepts = session.declare_publisher(f"{p}/percept", congestion_control=drop)
    heard = session.declare_publisher(f"{p}/speech/heard", congestion_control=block)

    def put(publisher, message):
        # A put before steward's subscriber is known is lost: give it a moment.
        deadline = time.monotonic() + 1.0
        while not publisher.matching_status.matching and time.monotonic() < deadline:
            time.sleep(0.002)
        publisher.put(json.dumps(message))

    said = queue.Queue()  # what steward said, (to, text), for a person waiting for it

    def say(text, to):
        print(f"python_robot says to {to}: {text}", file=sys.stderr)

    def hear(speaker, text):
        put(heard, {"v": VERSION, "speaker": speaker, "text": text})

    def listen(to, seconds):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            try:
                whom, text = said.get(timeout=max(0.0, deadline - time.monotonic()))
            except queue.Empty:
                return None
            if whom == to:
                return text
        return None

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
            said.put((msg.get("to"), msg.get("text", "")))
        except ValueError:
            print("python_robot: unreadable speech, ignored", file=sys.stderr)

    robot = Robot(opts.answer, say, hear, listen)

    # Whoever starts to listen (steward connecting, or coming back after the network
    # dropped) hears at once where the robot stands and what it holds.
    def on_matching(status):
        if status.matching:
            percepts.put(json.dumps(dict(robot.percept(), v=VERSION)))

    matching = percepts.declare_matching_listener(on_matching)

    def serve(payload):
        try:
            msg = json.loads(payload.decode("utf-8"))
            if not isinstance(msg, dict) or "id" not in msg:
                raise ValueError("no id")
        except ValueError as e:
            print(f"python_robot: an unreadable request ({e}), ignored", file=sys.stderr)
            return
        rid = msg["id"]
        if msg.get("v") not in READS:
            put(results, {"v": VERSION, "id": rid, "outcome": "failed",
                          "reason": f"this robot speaks version {VERSION}, not {msg.get('v')}"})
            return
        with lock:
            stop = rid in cancelled
            cancelled.discard(rid)
        if stop:
            put(results, {"v": VERSION, "id": rid, "outcome": "cancelled", "place": robot.place})
            return
        done = threading.Event()

        def still_at_it():
            while not done.wait(PROGRESS_EVERY):
                name = msg.get("action", {}).get("name")
                put(progress, {"v": VERSION, "id": rid, "left_s": PROGRESS_LEFT, "doing": name})

        ticker = threading.Thread(target=still_at_it, daemon=True)
        ticker.start()
        robot.running = rid
        try:
            outcome, reason, percept, met = robot.act(msg)
        finally:
            done.set()
            ticker.join()
            robot.running = None
        put(percepts, dict(percept, v=VERSION))
        result = {"v": VERSION, "id": rid, "outcome": outcome, "place": robot.place, "percept": percept}
        if reason:
            result["reason"] = reason
        if met:
            result["met"] = met
        put(results, result)

    def worker():
        while True:
            payload = work.get()
            if payload is None:
                return
            serve(payload)

    thread = threading.Thread(target=worker, daemon=True)
    thread.start()

    # Subscribers first, the liveliness token last: once steward sees it, it may send.
    subscribers = [
        session.declare_subscriber(f"{p}/action/request", on_request),
        session.declare_subscriber(f"{p}/action/cancel", on_cancel),
        session.declare_subscriber(f"{p}/speech/say", on_say),
    ]
    # A steward that starts again asks what the robot holds, carries and handed over.
    def on_state(query):
        query.reply(query.key_expr, json.dumps(dict(robot.state(), v=VERSION)))

    state = session.declare_queryable(f"{p}/robot/state", on_state)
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
    state.undeclare()
    matching.undeclare()
    for s in subscribers:
        s.undeclare()
    session.close()


if __name__ == "__main__":
    main()
