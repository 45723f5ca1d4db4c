#!/usr/bin/env python3
"""plot_check.py DIR - check the SVGs tests/repl/plot-files.sh wrote.

a.svg  a start's speed and bottle: the events F, G, I, D, S each a
       dashed line with its letter, in time order; the legend below the
       plot area (outside the frame).
s.svg  a sweep with two refused 12 bar starts: a series with
       data-outcome="failure" whose two crosses stand at 12 bar, a legend
       entry for it, and no polyline vertex at 12 bar.
m.svg  a map: 4 x 3 cells, the 12 bar column's three as failure crosses.
h.svg  a histogram: one filled outline whose heights add up to the
       successful starts, which the title counts.
c.svg  the CDF: a step line rising from 0 to 1.
Exit 1 with the reason on a failure.
"""
import re
import sys
import xml.etree.ElementTree as ET

NS = "{http://www.w3.org/2000/svg}"


def fail(msg):
    print(msg)
    sys.exit(1)


def load(path):
    return ET.parse(path).getroot()


def groups(root, cls):
    return [g for g in root.iter(NS + "g") if cls in g.get("class", "").split()]


def frame(root):
    """The plot area: the first unfilled rect with a black stroke."""
    for r in root.iter(NS + "rect"):
        if r.get("fill") == "none" and r.get("stroke") == "#000":
            x, y = float(r.get("x")), float(r.get("y"))
            return x, y, x + float(r.get("width")), y + float(r.get("height"))
    fail("no plot frame")


def points(poly):
    return [tuple(map(float, p.split(","))) for p in poly.get("points").split()]


def trace(d):
    root = load(d + "/a.svg")
    ev = [g for g in groups(root, "event") if g.get("class") == "event"]
    tags = [g.find(NS + "text").text for g in ev]
    if tags != list("FGIDS"):
        fail("a.svg: events %s, want F G I D S" % tags)
    xs = [float(g.find(NS + "line").get("x1")) for g in ev]
    if xs != sorted(xs):
        fail("a.svg: events out of time order")
    x0, y0, x1, y1 = frame(root)
    for t in groups(root, "legend")[0].iter(NS + "text"):
        if float(t.get("y")) <= y1:
            fail("a.svg: legend text at y %s inside the plot area" % t.get("y"))
    title = root.find(NS + "title").text
    if title != "start 1: speed and bottle against time":
        fail("a.svg: title %r" % title)


def sweep(d):
    root = load(d + "/s.svg")
    x0, y0, x1, y1 = frame(root)
    # the x axis runs 12 .. 30 bar over the frame
    at12 = x0
    series = groups(root, "series")
    bad = [g for g in series if g.get("data-outcome") == "failure"]
    if len(bad) != 1:
        fail("s.svg: %d failure series" % len(bad))
    marks = bad[0].findall(NS + "path")
    if len(marks) != 2 or bad[0].get("data-points") != "2":
        fail("s.svg: failure series has %d marks" % len(marks))
    for m in marks:
        mx = float(re.match(r"M([-\d.]+)", m.get("d")).group(1)) + 4
        if abs(mx - at12) > 0.1:
            fail("s.svg: a failure mark at x %.2f, not at 12 bar (%.2f)"
                 % (mx, at12))
    if not re.search("start failed", bad[0].get("data-name")):
        fail("s.svg: failure series named %r" % bad[0].get("data-name"))
    entries = [g for g in groups(root, "entry") if "failure" in
               g.get("class").split()]
    if len(entries) != 1:
        fail("s.svg: %d legend entries for the failures" % len(entries))
    for g in series:
        for poly in g.iter(NS + "polyline"):
            for x, y in points(poly):
                if abs(x - at12) < 0.1:
                    fail("s.svg: %s has a vertex at 12 bar"
                         % g.get("data-name"))


def heatmap(d):
    root = load(d + "/m.svg")
    m = groups(root, "map")
    if len(m) != 1 or m[0].get("data-cells") != "12":
        fail("m.svg: no map of 12 cells")
    failed = [g for g in m[0] if g.get("data-outcome") == "failure"]
    if len(failed) != 3:
        fail("m.svg: %d failed cells, want the 12 bar column's 3" % len(failed))
    cols = set(g.find(NS + "rect").get("x") for g in failed)
    if len(cols) != 1:
        fail("m.svg: the failed cells are not one column")
    if len([r for r in m[0] if r.tag == NS + "rect"]) != 9:
        fail("m.svg: want 9 coloured cells")


def hist(d):
    root = load(d + "/h.svg")
    ok = int(re.search(r"over (\d+) successful", root.find(NS + "title").text)
             .group(1))
    s = groups(root, "series")[0]
    poly = s.find(NS + "polyline")
    if poly.get("fill") in (None, "none"):
        fail("h.svg: the histogram is not filled")
    x0, y0, x1, y1 = frame(root)
    # the y scale from the tick labels: value of the bottom and top ticks
    ticks = [t for t in groups(root, "ticks")[0].iter(NS + "text")
             if t.get("text-anchor") == "end"]
    ys = sorted((float(t.get("y")) - 4, float(t.text)) for t in ticks)
    (ytop, vtop), (ybot, vbot) = ys[0], ys[-1]
    per = (vtop - vbot) / (ybot - ytop)
    pts = points(poly)
    total = sum(round((ybot - pts[i][1]) * per + vbot)
                for i in range(1, len(pts) - 1, 2))
    if total != ok:
        fail("h.svg: bins add up to %d starts, the title says %d" % (total, ok))
    if not any("start failed" in g.get("data-name", "")
               for g in groups(root, "series")):
        fail("h.svg: the failed starts are not counted in the legend")


def cdf(d):
    root = load(d + "/c.svg")
    pts = points(groups(root, "series")[0].find(NS + "polyline"))
    if any(b[0] < a[0] - 1e-9 or b[1] > a[1] + 1e-9
           for a, b in zip(pts, pts[1:])):
        fail("c.svg: the CDF goes back or down")


def main():
    d = sys.argv[1]
    trace(d)
    sweep(d)
    heatmap(d)
    hist(d)
    cdf(d)


if __name__ == "__main__":
    main()
