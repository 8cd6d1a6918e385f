#!/usr/bin/env python3
"""Writes the large problems of examples/problems/large/ (issue 17): scenes in the spirit of the
paper's, with many obstacle pieces, generated deterministically from a seed.

  scripts/generate-large-problems.py [--seed N] [--maze-cells N] [--books N] [--pebbles N] [--out DIR]

- large_maze_push.yaml (planar world): a block pushed with one finger through a perfect maze of
  --maze-cells x --maze-cells cells (depth-first maze from the seed) whose walls are 0.5 m bricks,
  from the corner cell (0, 0) to the opposite corner.
- large_shelf_book.yaml (vertical world): a bookshelf of three levels filled with --books books of
  random widths and heights per level; the last book of the middle level, its neighbour too close
  for a finger, must be tipped out into the free space at the end of its shelf and lie flat there.
- large_bin_clutter.yaml (vertical world): a bin whose floor is covered with --pebbles small convex
  pebbles (embedded 2 cm in the floor, so the floor's outline is long) and whose walls carry pegs; a
  block resting on the floor at the left must be lifted out over the rim.

The same arguments give byte-identical files (Python's random with the given seed, floats printed
with repr). Existing files in DIR are overwritten: DIR is the generator's own output directory.
Python 3 standard library only.
"""

import argparse
import math
import os
import random
import sys

FORMAT = "cmgp-problem/1"

# Maze geometry [m].
MAZE_CELL = 2.5          # cell pitch
MAZE_WALL = 0.5          # wall thickness; walls are square-section bricks of this length
MAZE_BLOCK = 1.0         # side of the pushed block
# Shelf geometry [m].
SHELF_LEVELS = 3
SHELF_BOARD = 0.2        # board thickness
SHELF_LEVEL_HEIGHT = 2.6  # clear height of a level
SHELF_FREE = 2.6         # free board length at the end of the middle level
SHELF_GAP = 0.11         # gap between the target book and its neighbour (< a finger's 0.3 m diameter)
BOOK_WIDTH = (0.15, 0.45)
BOOK_HEIGHT = (1.2, 2.2)
TARGET_BOOK = (0.6, 2.0)  # width, height of the book to extract
# Bin geometry [m].
BIN_WIDTH = 7.0          # inner width
BIN_HEIGHT = 2.5         # rim height above the floor's top
BIN_WALL = 0.5
BIN_BLOCK = 0.8          # side of the block to lift out
BIN_CLEAR = 1.6          # floor length kept free of pebbles at the left, where the block rests
PEBBLE_SIZE = (0.06, 0.2)
PEBBLE_EMBED = 0.02      # pebbles sink this far into the floor (they join the floor's outline)
PEG_LENGTH = 0.3
PEG_THICKNESS = 0.08
VERTICAL_WORLD = ["  type: vertical", "  gravity: [0.0, -10.0]"]


def number(x):
    """A float as YAML text, exactly (repr round-trips)."""
    return repr(float(x))


def box(name, cx, cy, w, h):
    return "  - {name: %s, box: {center: [%s, %s], size: [%s, %s], angle: 0.0}}" % (
        name, number(cx), number(cy), number(w), number(h))


def polygon(name, vertices):
    return "  - {name: %s, polygon: [%s]}" % (name, ", ".join("[%s, %s]" % (number(x), number(y)) for x, y in vertices))


def square(side):
    h = side / 2.0
    return "    - [[%s, %s], [%s, %s], [%s, %s], [%s, %s]]" % tuple(number(v) for v in (-h, -h, h, -h, h, h, -h, h))


def rectangle(w, h):
    a, b = w / 2.0, h / 2.0
    return "    - [[%s, %s], [%s, %s], [%s, %s], [%s, %s]]" % tuple(number(v) for v in (-a, -b, a, -b, a, b, -a, b))


def problem_yaml(name, description, world, piece, environment, fingers, start, goal, tolerance, bounds):
    """One problem file (docs/problem-format.md): `world` and `fingers` are the lines of those blocks,
    `piece` the object's one convex piece, `start` and `goal` poses, `tolerance` the goal radii as YAML
    text, `bounds` three (min, max) ranges."""
    return "\n".join([
        "format: " + FORMAT,
        "name: " + name,
        'description: "%s"' % description,
        "world:",
    ] + world + [
        "object:",
        "  pieces:",
        piece,
        "  mass: 1.0",
        "environment:",
    ] + environment + [
        "friction: {environment: 0.3, manipulator: 0.8}",
        "fingers:",
    ] + fingers + [
        "start: [%s]" % ", ".join(number(v) for v in start),
        "goal:",
        "  pose: [%s]" % ", ".join(number(v) for v in goal),
        "  tolerance: " + tolerance,
        "bounds: [%s]" % ", ".join("[%s, %s]" % (number(lo), number(hi)) for lo, hi in bounds),
    ]) + "\n"


def maze_walls(cells, rng):
    """The walls of a perfect maze (randomised depth-first search): a set of (kind, i, j) where
    ("h", i, j) is the wall below cell (i, j) (j = cells: the top border) and ("v", i, j) the wall
    left of it (i = cells: the right border)."""
    walls = {("h", i, j) for i in range(cells) for j in range(cells + 1)}
    walls |= {("v", i, j) for i in range(cells + 1) for j in range(cells)}
    visited = {(0, 0)}
    stack = [(0, 0)]
    while stack:
        i, j = stack[-1]
        options = [(di, dj) for di, dj in ((1, 0), (-1, 0), (0, 1), (0, -1))
                   if 0 <= i + di < cells and 0 <= j + dj < cells and (i + di, j + dj) not in visited]
        if not options:
            stack.pop()
            continue
        di, dj = rng.choice(options)
        if di == 1:
            walls.discard(("v", i + 1, j))
        elif di == -1:
            walls.discard(("v", i, j))
        elif dj == 1:
            walls.discard(("h", i, j + 1))
        else:
            walls.discard(("h", i, j))
        visited.add((i + di, j + dj))
        stack.append((i + di, j + dj))
    return walls


def maze_problem(cells, rng, seed):
    # Wall centre lines on the grid x = i * MAZE_CELL, y = j * MAZE_CELL; a wall of one cell is
    # bricks of MAZE_WALL x MAZE_WALL, from one grid corner to the next, corners included once.
    bricks = set()
    per_cell = int(round(MAZE_CELL / MAZE_WALL))
    for kind, i, j in sorted(maze_walls(cells, rng)):
        for k in range(per_cell + 1):
            if kind == "h":
                bricks.add((i * per_cell + k, j * per_cell))
            else:
                bricks.add((i * per_cell, j * per_cell + k))
    environment = [box("brick_%d_%d" % b, b[0] * MAZE_WALL, b[1] * MAZE_WALL, MAZE_WALL, MAZE_WALL)
                   for b in sorted(bricks)]
    centre = lambda i: (i + 0.5) * MAZE_CELL
    inner = MAZE_WALL / 2.0
    extent = cells * MAZE_CELL
    description = ("Generated (scripts/generate-large-problems.py --seed %d --maze-cells %d): planar pushing with one "
                   "finger of a 1 x 1 block through a %d x %d maze of %d bricks, from the corner cell to the opposite "
                   "one." % (seed, cells, cells, cells, len(bricks)))
    return problem_yaml("large_maze_push", description,
                        ["  type: planar", "  support: {max_force: 1.0, max_torque: 2.23606797749979}"],
                        square(MAZE_BLOCK), environment, ["  count: 1", "  radius: 0.125"],
                        (centre(0), centre(0), 0.0), (centre(cells - 1), centre(cells - 1), 0.0),
                        "[0.5, 0.5, null]", ((inner, extent - inner), (inner, extent - inner), (-math.pi, math.pi)))


def shelf_problem(books, rng, seed):
    environment = []
    target_w, target_h = TARGET_BOOK
    # Each level's row of books starts at x = 0; the middle level ends with the target book, then
    # SHELF_FREE of free board; the shelf is as long as its longest row.
    rows = []
    for level in range(SHELF_LEVELS):
        widths = [rng.uniform(*BOOK_WIDTH) for _ in range(books)]
        heights = [rng.uniform(*BOOK_HEIGHT) for _ in range(books)]
        rows.append((widths, heights))
    middle = SHELF_LEVELS // 2
    lengths = []
    for level, (widths, _) in enumerate(rows):
        length = sum(widths)
        if level == middle:
            length += SHELF_GAP + target_w + SHELF_FREE
        lengths.append(length)
    shelf_length = max(lengths)
    pitch = SHELF_BOARD + SHELF_LEVEL_HEIGHT
    for level in range(SHELF_LEVELS + 1):
        environment.append(box("board_%d" % level, shelf_length / 2.0, level * pitch - SHELF_BOARD / 2.0,
                               shelf_length + 2.0 * SHELF_BOARD, SHELF_BOARD))
    top = SHELF_LEVELS * pitch
    environment.append(box("left_side", -SHELF_BOARD / 2.0, top / 2.0 - SHELF_BOARD / 2.0, SHELF_BOARD,
                           top + SHELF_BOARD))
    environment.append(box("right_side", shelf_length + SHELF_BOARD / 2.0, top / 2.0 - SHELF_BOARD / 2.0, SHELF_BOARD,
                           top + SHELF_BOARD))
    for level, (widths, heights) in enumerate(rows):
        base = level * pitch
        x = 0.0
        for k, (w, h) in enumerate(zip(widths, heights)):
            environment.append(box("book_%d_%d" % (level, k), x + w / 2.0, base + h / 2.0, w, h))
            x += w
    base = middle * pitch
    target_x = sum(rows[middle][0]) + SHELF_GAP + target_w / 2.0
    free_centre = target_x + target_w / 2.0 + SHELF_FREE / 2.0
    description = ("Generated (scripts/generate-large-problems.py --seed %d --books %d): a %d-level bookshelf of %d "
                   "books; tip the last book of the middle level, its neighbour too close for a finger, out into the "
                   "free space and lay it flat." % (seed, books, SHELF_LEVELS, SHELF_LEVELS * books))
    return problem_yaml("large_shelf_book", description, VERTICAL_WORLD, rectangle(target_w, target_h), environment,
                        ["  count: 2", "  radius: 0.15", "  max_normal_force: 100.0"],
                        (target_x, base + target_h / 2.0, 0.0), (free_centre, base + target_w / 2.0, -math.pi / 2.0),
                        "[%s, 0.2, 0.2]" % number(SHELF_FREE / 2.0 - target_h / 2.0),
                        ((target_x - target_w, shelf_length), (base, base + SHELF_LEVEL_HEIGHT), (-math.pi, math.pi)))


def pebble(rng, cx):
    """A random convex pebble (4 to 7 vertices on a jittered circle) with its lowest point
    PEBBLE_EMBED below the floor's top y = 0, CCW."""
    n = rng.randint(4, 7)
    radius = rng.uniform(*PEBBLE_SIZE) / 2.0
    phase = rng.uniform(0.0, 2.0 * math.pi)
    angles = sorted(phase + 2.0 * math.pi * (k + rng.uniform(-0.25, 0.25)) / n for k in range(n))
    points = [(radius * math.cos(a), radius * math.sin(a)) for a in angles]
    lowest = min(y for _, y in points)
    return [(cx + x, y - lowest - PEBBLE_EMBED) for x, y in points]


def bin_problem(pebbles, rng, seed):
    environment = [
        box("floor", BIN_WIDTH / 2.0, -0.5, BIN_WIDTH + 2.0 * BIN_WALL, 1.0),
        box("left_wall", -BIN_WALL / 2.0, BIN_HEIGHT / 2.0, BIN_WALL, BIN_HEIGHT),
        box("right_wall", BIN_WIDTH + BIN_WALL / 2.0, BIN_HEIGHT / 2.0, BIN_WALL, BIN_HEIGHT),
    ]
    for k in range(pebbles):
        environment.append(polygon("pebble_%d" % k, pebble(rng, rng.uniform(BIN_CLEAR, BIN_WIDTH - PEBBLE_SIZE[1]))))
    # Pegs on the right wall, below the rim, where the block never needs to pass.
    for k, y in enumerate((0.8, 1.4, 2.0)):
        environment.append(box("peg_%d" % k, BIN_WIDTH - PEG_LENGTH / 2.0, y, PEG_LENGTH, PEG_THICKNESS))
    start_x = BIN_CLEAR / 2.0
    description = ("Generated (scripts/generate-large-problems.py --seed %d --pebbles %d): a block resting in a bin "
                   "whose floor is covered with %d pebbles must be lifted out over the rim." % (seed, pebbles, pebbles))
    return problem_yaml("large_bin_clutter", description, VERTICAL_WORLD, square(BIN_BLOCK), environment,
                        ["  count: 2", "  radius: 0.15"], (start_x, BIN_BLOCK / 2.0, 0.0),
                        (BIN_WIDTH / 2.0, BIN_HEIGHT + 1.0, 0.0), "[%s, 0.5, null]" % number(BIN_WIDTH / 2.0),
                        ((0.0, BIN_WIDTH), (0.0, BIN_HEIGHT + 2.0), (-math.pi, math.pi)))


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--seed", type=int, default=17, help="random seed (default 17)")
    parser.add_argument("--maze-cells", type=int, default=6, help="maze cells per side (default 6)")
    parser.add_argument("--books", type=int, default=300, help="books per shelf level (default 300)")
    parser.add_argument("--pebbles", type=int, default=2000, help="pebbles in the bin (default 2000)")
    default_out = os.path.join(os.path.dirname(os.path.abspath(__file__)), os.pardir, "examples", "problems", "large")
    parser.add_argument("--out", default=os.path.normpath(default_out), help="output directory (default: %(default)s)")
    args = parser.parse_args(argv)
    for name, value, least in (("--maze-cells", args.maze_cells, 2), ("--books", args.books, 1),
                               ("--pebbles", args.pebbles, 0)):
        if value < least:
            parser.error("%s must be at least %d, got %d" % (name, least, value))
    os.makedirs(args.out, exist_ok=True)
    # One generator per scene, so that each file depends only on the seed and its own size.
    scenes = (
        ("large_maze_push.yaml", maze_problem(args.maze_cells, random.Random(args.seed), args.seed)),
        ("large_shelf_book.yaml", shelf_problem(args.books, random.Random(args.seed), args.seed)),
        ("large_bin_clutter.yaml", bin_problem(args.pebbles, random.Random(args.seed), args.seed)),
    )
    for name, text in scenes:
        with open(os.path.join(args.out, name), "w", encoding="utf-8") as f:
            f.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
