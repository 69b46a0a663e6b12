#!/usr/bin/env python3
"""The folder-level include graph of core/ (src/, include/, support/), app/
and render/ has no cycle.

    python3 tests/layout/include_graph.py [--print] [--root DIR]

A folder's node is its directory; an edge A -> B when a file in A includes
a header in B, the include resolved as the build resolves it
(includes.py). Fails listing every cycle, each edge with the includes that
make it; --print prints the graph too. Standard library only.
"""
import argparse
import sys

import includes


def graph(incs):
    """{A: {B: [includes from A into B]}}, every folder a node."""
    g = {}
    for inc in incs:
        a = inc.path.rsplit("/", 1)[0]
        g.setdefault(a, {})
        if inc.folder is not None:
            g.setdefault(inc.folder, {})
            if inc.folder != a:
                g[a].setdefault(inc.folder, []).append(inc)
    return g


def cycles(g):
    """Every elementary cycle, each once, from its least node."""
    out = []

    def walk(start, node, path, on_path):
        for nxt in sorted(g[node]):
            if nxt == start:
                out.append(path + [start])
            elif nxt > start and nxt not in on_path:
                on_path.add(nxt)
                walk(start, nxt, path + [nxt], on_path)
                on_path.discard(nxt)

    for start in sorted(g):
        walk(start, start, [start], {start})
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--print", action="store_true", help="print the graph")
    ap.add_argument("--root", help="the source tree (default: this file's)")
    args = ap.parse_args()
    r = includes.Resolver(includes.root_of(args.root))
    incs = r.all()
    errors = [i for i in incs if i.error]
    for i in errors:
        print(f"{i.where()}: {i.error}")
    g = graph(incs)
    if args.print:
        for a in sorted(g):
            print(a + " -> " + (", ".join(f"{b} ({len(g[a][b])})" for b in sorted(g[a]))
                                if g[a] else "nothing"))
        print()
    found = cycles(g)
    for c in found:
        print("cycle: " + " -> ".join(c))
        for a, b in zip(c, c[1:]):
            via = g[a][b]
            more = f" (and {len(via) - 1} more)" if len(via) > 1 else ""
            print(f"  {a} -> {b}: {via[0].where()}{more}")
    print(f"include_graph: {len(g)} folders, {sum(len(e) for e in g.values())} edges, "
          f"{len(found)} cycle(s), {len(errors)} include(s) not resolved")
    return 1 if found or errors else 0


if __name__ == "__main__":
    sys.exit(main())
