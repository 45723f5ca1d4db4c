#!/usr/bin/env python3
"""html_check.py PAGE - check a `report --html' page and list its plots.

The page must parse as HTML with every element closed in order (void
elements aside), fetch nothing (no script, link, img, iframe, object, no
src or href attribute and no url() in its style), and each inline <svg>
must be well-formed XML on its own.  Each plot's series must hold as many
points as its data-points says: a polyline's coordinate pairs, or a mark
series' circles and crosses, or a bar series' rectangles.  Printed on success, for the test to compare
with what airstart itself says the run held:

    svg TITLE
    series NAME POINTS

one line each, tab-separated.  Exit 1 with the reason on a failure.
"""
import sys
import xml.etree.ElementTree as ET
from html.parser import HTMLParser

VOID = {"meta", "br", "hr", "img", "input", "link", "area", "base", "col",
        "embed", "source", "track", "wbr"}
FETCHING = {"script", "link", "img", "iframe", "object", "embed", "source"}


class Page(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.stack = []
        self.errors = []
        self.svgs = []        # [title, [[name, points, data-points]]]
        self.series = None
        self.in_title = False
        self.doctype = False
        self.style = ""
        self.in_style = False

    def fail(self, msg):
        line, col = self.getpos()
        self.errors.append("line %d col %d: %s" % (line, col + 1, msg))

    def handle_decl(self, decl):
        self.doctype = self.doctype or decl.lower() == "doctype html"

    def handle_starttag(self, tag, attrs):
        self.open(tag, dict(attrs), selfclosing=False)

    def handle_startendtag(self, tag, attrs):
        self.open(tag, dict(attrs), selfclosing=True)

    def open(self, tag, a, selfclosing):
        if tag in FETCHING:
            self.fail("<%s> fetches or runs something" % tag)
        for k in ("src", "href", "xlink:href"):
            if k in a:
                self.fail("<%s %s=...> refers to another file" % (tag, k))
        in_svg = any(t == "svg" for t in self.stack)
        if tag == "svg":
            if in_svg:
                self.fail("an <svg> inside an <svg>")
            self.svgs.append(["", []])
        elif in_svg and tag == "title" and self.svgs[-1][0] == "":
            self.in_title = True
        elif in_svg and tag == "g" and a.get("class") == "series":
            self.series = [a.get("data-name", ""), 0,
                           int(a.get("data-points", "-1"))]
            self.svgs[-1][1].append(self.series)
        elif self.series is not None and tag == "polyline":
            self.series[1] += len(a.get("points", "").split())
        elif self.series is not None and tag in ("circle", "path", "rect"):
            self.series[1] += 1
        if tag == "style":
            self.in_style = True
        # in SVG any element may close itself; in HTML only void ones
        # stand alone
        if tag not in VOID and not (selfclosing and in_svg):
            self.stack.append(tag)

    def handle_endtag(self, tag):
        if tag in VOID:
            return
        if not self.stack or self.stack[-1] != tag:
            self.fail("</%s> closes <%s>" % (tag, self.stack[-1]
                                             if self.stack else "nothing"))
            return
        self.stack.pop()
        if tag == "g" and self.series is not None:
            self.series = None
        if tag == "title":
            self.in_title = False
        if tag == "style":
            self.in_style = False

    def handle_data(self, data):
        if self.in_title:
            self.svgs[-1][0] += data
        if self.in_style:
            self.style += data


def main():
    text = open(sys.argv[1], encoding="utf-8").read()
    p = Page()
    p.feed(text)
    p.close()
    if not p.doctype:
        p.errors.append("no <!DOCTYPE html>")
    if p.stack:
        p.errors.append("left open at the end: " + " ".join(p.stack))
    if "url(" in p.style or "@import" in p.style:
        p.errors.append("the style fetches something")
    if "<html" not in text:
        p.errors.append("no <html")
    # each inline SVG is XML as the plot library wrote it
    at = 0
    for k in range(len(p.svgs)):
        start = text.index("<svg", at)
        end = text.index("</svg>", start) + len("</svg>")
        try:
            ET.fromstring(text[start:end])
        except ET.ParseError as e:
            p.errors.append("svg %d is not well-formed XML: %s" % (k + 1, e))
        at = end
    for title, series in p.svgs:
        for name, n, said in series:
            if n != said:
                p.errors.append("%s, %s: %d points drawn, data-points %d"
                                % (title, name, n, said))
    if p.errors:
        print("\n".join(p.errors))
        return 1
    for title, series in p.svgs:
        print("svg\t%s" % title)
        for name, n, _ in series:
            print("series\t%s\t%d" % (name, n))
    return 0


if __name__ == "__main__":
    sys.exit(main())
