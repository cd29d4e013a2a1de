"""The drawings as a person sees them: each packaged FMU's documentation page, and the
README's drawing, rendered by headless Chromium. Every drawing must be non-empty, every
part of it inside its viewBox, no two texts may overlap and no label may cross the page
edge. Each archive carries its icon `model.png` (FMI 2.0 section 2.3), a 256 px PNG.

Chromium is $CHROMIUM, else `chromium` on the PATH. `cargo xtask test` installs it (Debian
package `chromium`); there a missing Chromium fails, in a bare pytest run it skips, as
OMSimulator's tests do. Screenshots of SeatedHuman's page and of the README's drawing are
kept in <target>/pictures-check/ for a look.
"""

import json
import os
import shutil
import struct
import subprocess
import time
import zipfile
from pathlib import Path

import pytest

from conftest import ROOT, find_fmu, target_dirs

MODEL_IDENTIFIERS = sorted(p.stem for p in (ROOT / "modelDescription").glob("*.xml"))
ICON_PX = 256

# Runs in the page after load: measures every drawing and writes the result into the DOM,
# which `--dump-dom` prints.
MEASURE = """
<pre id="picture-check"></pre>
<script>
(function () {
  const slack = 0.75;
  const width = document.documentElement.clientWidth;
  const inside = (b, vb) => b.x >= vb.x - slack && b.y >= vb.y - slack &&
    b.x + b.width <= vb.x + vb.width + slack && b.y + b.height <= vb.y + vb.height + slack;
  const out = [];
  document.querySelectorAll("svg.model-drawing").forEach((svg) => {
    const vb = svg.viewBox.baseVal;
    const rect = svg.getBoundingClientRect();
    const outside = [];
    svg.querySelectorAll("text, g.body, g.spring, g.damper, g.joint, g.scale-bar, g.axes").forEach((el) => {
      const b = el.getBBox();
      if (!inside(b, vb)) outside.push((el.getAttribute("class") || "") + " " + (el.dataset.name || el.textContent));
    });
    const texts = [...svg.querySelectorAll("text")].map((t) => [t.getBBox(), t.textContent, t.getBoundingClientRect(), t]);
    // every text against every other and against the scale bar and the axes it is not part of
    const keys = [...svg.querySelectorAll("g.scale-bar, g.axes")].map((g) => [g.getBBox(), g.getAttribute("class"), g]);
    const overlap = (a, b) => a.x < b.x + b.width - slack && b.x < a.x + a.width - slack && a.y < b.y + b.height - slack && b.y < a.y + a.height - slack;
    const overlaps = [];
    for (let i = 0; i < texts.length; i++) {
      for (let j = i + 1; j < texts.length; j++) {
        if (overlap(texts[i][0], texts[j][0])) overlaps.push(texts[i][1] + " / " + texts[j][1]);
      }
      for (const [box, name, g] of keys) {
        if (!g.contains(texts[i][3]) && overlap(texts[i][0], box)) overlaps.push(texts[i][1] + " / " + name);
      }
    }
    const offPage = texts.filter(([, , r]) => r.left < 0 || r.right > width).map(([, t]) => t);
    const fig = svg.closest("figure");
    out.push({
      figure: fig ? fig.dataset.figure : "svg",
      width: rect.width, height: rect.height,
      parts: svg.querySelectorAll("g.body, g.spring, g.damper").length,
      texts: texts.length, outside: outside, overlaps: overlaps, off_page: offPage,
    });
  });
  document.getElementById("picture-check").textContent = JSON.stringify({figures: document.querySelectorAll("figure").length, drawings: out});
})();
</script>
"""


def chromium():
    exe = os.environ.get("CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    if exe:
        return exe
    message = "Chromium not found ($CHROMIUM or `chromium` on the PATH; Debian package `chromium`)"
    if os.environ.get("SEATED_HUMAN_PLATFORMS"):  # set by `cargo xtask test`, which installs it
        pytest.fail(message)
    pytest.skip(message + ": rendering tests skipped")


def run_chromium(exe, profile, *args):
    command = [exe, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
               "--disable-background-networking", "--disable-component-update", "--disable-sync",
               f"--user-data-dir={profile}", "--hide-scrollbars", *args]
    result = subprocess.run(command, capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr[-2000:]
    return result.stdout


def screenshot_dir():
    d = target_dirs()[0] / "pictures-check"
    d.mkdir(parents=True, exist_ok=True)
    return d


def fmu_of(identifier):
    path = find_fmu().with_name(f"{identifier}.fmu")
    if not path.is_file():
        pytest.fail(f"{path} does not exist: `cargo xtask fmu` packages one FMU per modelDescription/*.xml")
    return path


def measure(exe, page, tmp_path):
    """Render `page` (an HTML file), return the measurements of its drawings."""
    html = page.read_text(encoding="utf-8")
    probe = page.with_name(page.stem + "-probe.html")
    probe.write_text(html.replace("</body>", MEASURE + "</body>") if "</body>" in html else
                     f"<!DOCTYPE html><html><body style='margin:0'>{html}{MEASURE}</body></html>", encoding="utf-8")
    dom = run_chromium(exe, tmp_path / "profile", "--window-size=1280,1000", "--dump-dom", probe.as_uri())
    start = dom.index('<pre id="picture-check">') + len('<pre id="picture-check">')
    return json.loads(dom[start:dom.index("</pre>", start)].replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))


def check(result, where):
    assert result["drawings"], f"{where}: no drawing rendered"
    for d in result["drawings"]:
        name = f"{where}: {d['figure']}"
        assert d["width"] > 100 and d["height"] > 100, f"{name}: rendered {d['width']}×{d['height']} px"
        assert d["parts"] >= 3, f"{name}: {d['parts']} bodies, springs and dampers drawn"
        assert d["outside"] == [], f"{name}: outside the viewBox: {d['outside']}"
        assert d["overlaps"] == [], f"{name}: overlapping texts: {d['overlaps']}"
        assert d["off_page"] == [], f"{name}: texts across the page edge: {d['off_page']}"


def test_documentation_pages_render_every_drawing_inside_its_box(tmp_path):
    exe = chromium()
    started = time.monotonic()
    for identifier in MODEL_IDENTIFIERS:
        d = tmp_path / identifier
        with zipfile.ZipFile(fmu_of(identifier)) as z:
            z.extract("documentation/index.html", d)
        page = d / "documentation" / "index.html"
        result = measure(exe, page, tmp_path)
        assert result["figures"] == len(result["drawings"]), f"{identifier}: a figure without its drawing"
        check(result, identifier)
        if identifier == "SeatedHuman":  # one screenshot to look at; the others are measured only
            run_chromium(exe, tmp_path / "profile", "--window-size=1280,4000",
                         f"--screenshot={screenshot_dir() / (identifier + '.png')}", page.as_uri())
    print(f"{len(MODEL_IDENTIFIERS)} pages rendered and measured in {time.monotonic() - started:.1f} s")


def test_readme_drawing_renders_inside_its_box(tmp_path):
    exe = chromium()
    svg = ROOT / "docs" / "images" / "seated_human.svg"
    page = tmp_path / "readme.html"
    page.write_text(svg.read_text(encoding="utf-8"), encoding="utf-8")
    check(measure(exe, page, tmp_path), "docs/images/seated_human.svg")
    run_chromium(exe, tmp_path / "profile", "--window-size=1000,800",
                 f"--screenshot={screenshot_dir() / 'readme_drawing.png'}", svg.as_uri())


@pytest.mark.parametrize("identifier", MODEL_IDENTIFIERS)
def test_archive_carries_its_icon(identifier):
    with zipfile.ZipFile(fmu_of(identifier)) as z:
        assert "model.png" in z.namelist(), f"{identifier}: no model.png at the archive root"
        png = z.read("model.png")
    assert png[:8] == b"\x89PNG\r\n\x1a\n", f"{identifier}: model.png is not a PNG"
    width, height = struct.unpack(">II", png[16:24])
    assert (width, height) == (ICON_PX, ICON_PX), f"{identifier}: model.png is {width}×{height}"
