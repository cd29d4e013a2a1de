"""The calibration report as a person sees it: `seated-human calibrate` on a synthetic rig with
two undeclared effects, its report.html rendered by headless Chromium at 1000 px. The page
must not overflow its width (no table, figure or text beyond the window), it must say the
decision in one sentence, list both accepted effects with their intervals, and draw the
residual bars and the per-record figures. A screenshot is kept in
<target>/pictures-check/calibration_report.png.

Chromium as in test_pictures_browser.py: a missing one fails under `cargo xtask test`, skips
in a bare pytest run.
"""

import json

from conftest import run_cli
from test_pictures_browser import chromium, run_chromium, screenshot_dir

WIDTH_PX = 1000

MEASURE = """
<pre id="report-check"></pre>
<script>
(function () {
  const width = document.documentElement.clientWidth;
  const beyond = [...document.querySelectorAll("table, svg, p, h1, h2, h3, td, th")]
    .filter((e) => e.getBoundingClientRect().right > width + 0.5)
    .map((e) => e.tagName + ": " + (e.textContent || "").slice(0, 60));
  const svgs = [...document.querySelectorAll("svg")].map((s) => s.getBoundingClientRect());
  document.getElementById("report-check").textContent = JSON.stringify({
    width: width,
    scroll_width: document.documentElement.scrollWidth,
    beyond: beyond,
    decision: (document.querySelector(".decision") || {}).textContent || "",
    effect_headings: [...document.querySelectorAll("h3")].map((h) => h.textContent),
    interval_rows: document.querySelectorAll("h3 + p + table tr").length,
    figures: svgs.filter((r) => r.width > 200 && r.height > 50).length,
    bars: document.querySelectorAll("svg.bars rect").length,
  });
})();
</script>
"""


def test_report_fits_the_page_and_says_the_decision(cli, tmp_path):
    exe = chromium()
    lab, out = tmp_path / "lab", tmp_path / "out"
    run_cli(cli, "synth", "--out", str(lab), "--seed", "7", "--levels", "0.5,2", "--duration", "32",
            "--effect", "measurement_mass", "--effect-values", "6",
            "--effect", "sensor_filter", "--effect-values", "15", "--channel", "acceleration")
    run_cli(cli, "calibrate", str(lab), "--out", str(out), "--quiet")
    summary = json.loads((out / "summary.json").read_text())
    page = out / "report.html"
    probe = out / "report-probe.html"
    probe.write_text(page.read_text(encoding="utf-8").replace("</body>", MEASURE + "</body>"), encoding="utf-8")
    dom = run_chromium(exe, tmp_path / "profile", f"--window-size={WIDTH_PX},1000", "--dump-dom", probe.as_uri())
    start = dom.index('<pre id="report-check">') + len('<pre id="report-check">')
    result = json.loads(dom[start:dom.index("</pre>", start)].replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">"))
    run_chromium(exe, tmp_path / "profile", f"--window-size={WIDTH_PX},3000",
                 f"--screenshot={screenshot_dir() / 'calibration_report.png'}", page.as_uri())
    assert result["scroll_width"] <= result["width"], f"the page is {result['scroll_width']} px wide in a {result['width']} px window"
    assert result["beyond"] == [], f"beyond the page edge: {result['beyond']}"
    assert summary["decision"] in ("accepted", "ambiguous"), summary["reason"]
    assert summary["reason"] in result["decision"], result["decision"]
    classes = sorted(e["class"] for e in summary["effects"])
    assert classes == ["measurement_mass", "sensor_filter"], summary["reason"]
    assert len(result["effect_headings"]) == 2 and all(any(c in h for h in result["effect_headings"]) for c in classes), result["effect_headings"]
    assert result["interval_rows"] >= 3, result
    records = len(summary["records"])
    assert result["figures"] >= 2 * records, result  # modulus and phase per record (one channel at least)
    assert result["bars"] >= 2 * 4, result  # base and final bar per band
