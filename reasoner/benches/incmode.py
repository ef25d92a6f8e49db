# clingo's own application, as the `clingo` executable runs it, from the clingo package
# for Python (PyPI, `python3 -m pip install clingo==5.8.0`): for reasoner/benches/figures.rs.
#
# `python3 -m clingo` is not that application: its main grounds the base part and solves
# once, so `#include <incmode>.` does nothing there. An application that leaves `main`
# to clingo gets clingo's default one, which runs a program that includes <incmode> in
# clingo's incremental mode: base and check(0), then step(k) and check(k) for k = 1, 2, ...
# with query(k) on, one solve a step, until one is satisfiable.
#
#   python3 reasoner/benches/incmode.py FILE.lp [clingo's options]

import sys

from clingo.application import clingo_main


class Clingo:
    """An application with no `main` of its own (not derived from `Application`,
    whose `main` clingo 5.6 makes abstract): clingo runs its default main."""

    program_name = "clingo"


sys.exit(clingo_main(Clingo(), sys.argv[1:]))
