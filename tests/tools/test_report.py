#!/usr/bin/python3
"""`tailsweep report FILE -o PAGE` writes one self-contained HTML page that
parses, lists every transition case once in its sortable table (with the
status h5py reads), counts by status, embeds its figures as PNG data and
loads nothing from elsewhere. With --chromium the page is also rendered by
a headless Chromium; exit 77 (skipped) where none is installed.

    test_report.py TAILSWEEP FILE PAGE
    test_report.py --chromium PAGE      (a page written by the first form)
"""
import base64
import os
import shutil
import subprocess
import sys
import tempfile
from html.parser import HTMLParser

import h5py
import numpy as np

SKIPPED = 77


def text(value):
    return value.decode() if isinstance(value, bytes) else str(value)


class Page(HTMLParser):
    """Collects the rows of each table, the images and any external reference."""

    def __init__(self):
        super().__init__()
        self.tables, self.images, self.external, self.text = [], [], [], []
        self._cell = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "table":
            self.tables.append({"class": attrs.get("class", ""), "rows": []})
        elif tag == "tr" and self.tables:
            self.tables[-1]["rows"].append([])
        elif tag in ("td", "th"):
            self._cell = []
        elif tag == "img":
            self.images.append(attrs.get("src", ""))
        for key in ("src", "href"):
            if key in attrs and not attrs[key].startswith(("data:", "#")):
                self.external.append(attrs[key])

    def handle_endtag(self, tag):
        if tag in ("td", "th") and self._cell is not None:
            self.tables[-1]["rows"][-1].append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)
        self.text.append(data)


def screenshot(page):
    browser = next((shutil.which(b) for b in ("chromium", "chromium-browser") if shutil.which(b)), None)
    if browser is None:
        print("no chromium installed: the headless rendering check is skipped")
        return SKIPPED
    with tempfile.TemporaryDirectory() as tmp:
        shot = os.path.join(tmp, "page.png")
        subprocess.run([browser, "--headless", "--no-sandbox", "--disable-gpu", f"--user-data-dir={tmp}/profile",
                        f"--screenshot={shot}", "--window-size=1280,2400", "file://" + os.path.abspath(page)],
                       capture_output=True, timeout=120, check=True)
        import matplotlib.image
        pixels = matplotlib.image.imread(shot)
    assert pixels.shape[0] >= 1000 and pixels.std() > 0.05, "the rendered page is blank"
    print(f"chromium rendered {page}: {pixels.shape[1]} x {pixels.shape[0]} px")
    return 0


def main(tailsweep, path, page):
    done = subprocess.run([tailsweep, "report", path, "-o", page], capture_output=True, text=True)
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stdout + done.stderr
    parsed = Page()
    with open(page, encoding="utf-8") as f:
        parsed.feed(f.read())
    parsed.close()
    assert not parsed.external, f"the page loads {parsed.external}"
    assert parsed.images, "no figure embedded"
    for src in parsed.images:
        assert src.startswith("data:image/png;base64,")
        assert base64.b64decode(src.split(",", 1)[1])[:8] == b"\x89PNG\r\n\x1a\n"
    page_text = " ".join(parsed.text)
    with h5py.File(path, "r") as f:
        assert text(f.attrs["source"]) in page_text, "provenance: source missing"
        if "transitions" in f:
            cases = [t for t in parsed.tables if "cases" in t["class"].split()]
            assert len(cases) == 1 and "sortable" in cases[0]["class"], "one sortable table of cases"
            header, rows = cases[0]["rows"][0], cases[0]["rows"][1:]
            status = f["transitions/status"]
            labels = dict(zip(status.attrs["flag_values"].tolist(), text(status.attrs["flag_meanings"]).split()))
            want = [labels[int(s)] for s in status[()]]
            assert [int(r[header.index("case")]) for r in rows] == list(range(len(want))), "every case once"
            assert [r[header.index("status")] for r in rows] == want, "statuses as in the file"
            for label in set(want):
                assert f"{label} {want.count(label)}" in page_text, f"count of {label} missing"
        if "static" in f:
            codes = f["static/status"][0].ravel()
            labels = text(f["static/status"].attrs["flag_meanings"]).split()
            values, n = np.unique(codes, return_counts=True)
            summary = ", ".join(f"{labels[int(v)]} {c}" for v, c in zip(values, n))
            assert summary in page_text, f"static counts {summary!r} missing"
    print(f"{page}: {len(parsed.images)} figures, {sum(len(t['rows']) for t in parsed.tables)} table rows")
    return 0


if __name__ == "__main__":
    sys.exit(screenshot(sys.argv[2]) if sys.argv[1] == "--chromium" else main(*sys.argv[1:]))
