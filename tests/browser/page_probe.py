#!/usr/bin/env python3
"""page_probe.py - what tests/browser/report.sh asks of a page in Chromium.

  page_probe.py probe PAGE          PAGE with the probe script put first in
                                    its <head>, on standard output
  page_probe.py verdict DOM LOG WIDTH NFIG
                                    read the probe's findings back from the
                                    DOM that --dump-dom printed and the
                                    browser's log; exit 1 with every reason

The probe collects every error the page raises (window 'error' events,
a resource that failed to load included, and console.error) from before
the page's own content, and after the load writes into the DOM, as JSON
in <pre id="browser-probe">: the errors, the scrolling element's
scrollWidth and clientWidth, the page's height, each <svg> and <img>
with its laid-out width and height and its title, and the elements that
reach past the body's content box.  The verdict: no error
collected, no console line in the browser's log (the report has no
script, so any console message is the browser's: an SVG attribute it
could not read, a blocked load), as many figures laid out as the page
has <svg> elements, each at a non-zero size, no horizontal scroll
(scrollWidth no wider than the window nor than the visible width), and
no element past the right edge of the page's text (the body's content
box: a table that runs off the page beside the headings above it).
"""
import html
import json
import re
import sys

PROBE = r"""<script id="browser-probe-script">
(function () {
  var errs = [];
  window.addEventListener('error', function (ev) {
    var t = ev.target;
    errs.push(ev.message ? 'error: ' + ev.message
              : 'failed to load: ' + (t && t.tagName ? t.tagName : '?'));
  }, true);
  console.error = function () {
    errs.push('console.error: ' + Array.prototype.join.call(arguments, ' '));
  };
  window.addEventListener('load', function () {
    var figs = [], wide = [], se = document.scrollingElement;
    var body = document.body, bs = getComputedStyle(body);
    var edge = body.getBoundingClientRect().right -
               parseFloat(bs.paddingRight);
    document.querySelectorAll('svg, img').forEach(function (el) {
      var r = el.getBoundingClientRect(), t = el.querySelector('title');
      figs.push({tag: el.tagName.toLowerCase(), width: r.width,
                 height: r.height, title: t ? t.textContent : ''});
    });
    document.querySelectorAll('body *').forEach(function (el) {
      var r = el.getBoundingClientRect();
      if (r.right > edge + 0.5 && wide.length < 8)
        wide.push(el.tagName.toLowerCase() +
                  (el.className && el.className.baseVal === undefined &&
                   el.className ? '.' + el.className : '') +
                  ' reaches ' + Math.round(r.right) + ' px');
    });
    var out = {errors: errs, scrollWidth: se.scrollWidth,
               clientWidth: se.clientWidth, innerWidth: window.innerWidth,
               "height": se.scrollHeight, figures: figs, wide: wide,
               edge: edge};
    var pre = document.createElement('pre');
    pre.id = 'browser-probe';
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  });
})();
</script>
"""


def probe(page):
    text = open(page, encoding="utf-8").read()
    at = text.find("<head>")
    if at < 0:
        print("no <head> in %s" % page, file=sys.stderr)
        return 1
    at += len("<head>")
    sys.stdout.write(text[:at] + "\n" + PROBE + text[at:])
    return 0


def verdict(dom, log, width, nfig):
    bad = []
    m = re.search(r'<pre id="browser-probe">(.*?)</pre>',
                  open(dom, encoding="utf-8").read(), re.S)
    if not m:
        print("the probe wrote nothing: the page did not load, or its "
              "script did not run")
        return 1
    got = json.loads(html.unescape(m.group(1)))
    for e in got["errors"]:
        bad.append("page error: " + e)
    for line in open(log, encoding="utf-8", errors="replace"):
        if ":CONSOLE" in line:
            bad.append("console: " + line.strip())
    figs = got["figures"]
    if len(figs) != nfig:
        bad.append("%d figures laid out, the page has %d <svg>"
                   % (len(figs), nfig))
    for f in figs:
        if not (f["width"] > 0 and f["height"] > 0):
            bad.append("<%s> %r laid out at %g x %g px"
                       % (f["tag"], f["title"], f["width"], f["height"]))
    sw, cw = got["scrollWidth"], got["clientWidth"]
    if sw > width or sw > cw:
        bad.append("horizontal scroll at %d px: the page is %d px wide, "
                   "%d px visible" % (width, sw, cw))
    for w in got["wide"]:
        bad.append("past the page's right margin (%d px): %s"
                   % (got["edge"], w))
    if bad:
        print("\n".join(bad))
        return 1
    print("%d figures, page %d x %d px, visible width %d px"
          % (len(figs), sw, got["height"], cw))
    return 0


def main():
    if len(sys.argv) == 3 and sys.argv[1] == "probe":
        return probe(sys.argv[2])
    if len(sys.argv) == 6 and sys.argv[1] == "verdict":
        return verdict(sys.argv[2], sys.argv[3], int(sys.argv[4]),
                       int(sys.argv[5]))
    print(__doc__, file=sys.stderr)
    return 2


if __name__ == "__main__":
    sys.exit(main())
