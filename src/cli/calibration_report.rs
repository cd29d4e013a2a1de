//! Self-contained HTML report with inline SVG plots (plotters).

use crate::calibration::Outcome;
use plotters::prelude::*;

fn chart(title: &str, y_label: &str, log_y: bool, series: &[(&str, RGBColor, Vec<(f64, f64)>)]) -> String {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 300)).into_drawing_area();
        let _ = root.fill(&WHITE);
        let pts = series.iter().flat_map(|s| s.2.iter()).filter(|p| p.1.is_finite());
        let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
        for p in pts {
            x0 = x0.min(p.0);
            x1 = x1.max(p.0);
            let y = if log_y { p.1.max(1e-6).log10() } else { p.1 };
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        if !x0.is_finite() || x1 <= x0 {
            return String::new();
        }
        if y1 <= y0 {
            y1 = y0 + 1.0;
        }
        let pad = 0.05 * (y1 - y0);
        let Ok(mut c) = ChartBuilder::on(&root)
            .caption(title, ("sans-serif", 16))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(55)
            .build_cartesian_2d((x0.log10())..(x1.log10()), (y0 - pad)..(y1 + pad))
        else {
            return String::new();
        };
        let _ = c
            .configure_mesh()
            .x_desc("frequency [Hz]")
            .y_desc(y_label)
            .x_label_formatter(&|v| format!("{:.2}", 10f64.powf(*v)))
            .y_label_formatter(&|v| if log_y { format!("{:.3}", 10f64.powf(*v)) } else { format!("{v:.1}") })
            .draw();
        for (name, color, data) in series {
            let col = *color;
            let d: Vec<(f64, f64)> = data.iter().filter(|p| p.1.is_finite()).map(|p| (p.0.log10(), if log_y { p.1.max(1e-6).log10() } else { p.1 })).collect();
            if let Ok(a) = c.draw_series(LineSeries::new(d, col.stroke_width(2))) {
                a.label(*name).legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 18, y)], col.stroke_width(2)));
            }
        }
        let _ = c.configure_series_labels().background_style(WHITE.mix(0.8)).border_style(BLACK).draw();
        let _ = root.present();
    }
    svg
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

/// A number in engineering form with 4 significant digits.
fn num(v: f64) -> String {
    if v == 0.0 || (1e-3..1e5).contains(&v.abs()) {
        let digits = (3 - v.abs().max(1e-300).log10().floor() as i32).clamp(0, 6) as usize;
        format!("{v:.digits$}")
    } else {
        format!("{v:.3e}")
    }
}

/// One parameter row: name, value with unit, 95 % interval and its flags.
fn interval_row(i: &crate::calibration::Interval) -> String {
    let range = match (i.lower, i.upper) {
        (Some(lo), Some(hi)) => format!("{} – {}", num(lo), num(hi)),
        _ => "held".into(),
    };
    let mut flags = Vec::new();
    if i.at_bound {
        flags.push("at a bound");
    }
    if i.null_in_interval {
        flags.push("contains its null value");
    }
    format!("<tr><td><code>{}</code></td><td>{} {}</td><td>{range}</td><td>{}</td></tr>", esc(&i.name), num(i.value), esc(&i.unit), flags.join(", "))
}

/// The decision, the accepted effects with their intervals, the alternatives and the base.
fn decision_section(s: &crate::calibration::Summary) -> String {
    let mut body = format!("<p class=\"decision\"><b>{}</b>: {}</p>", esc(&s.decision), esc(&s.reason));
    body += &format!(
        "<table><tr><th>error, default model</th><th>base fit</th><th>final model</th><th>noise level</th><th>confidence</th><th>drive timing</th></tr><tr><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td>{:.3}</td><td>{}</td></tr></table>",
        s.error_default, s.error_before, s.error_after, s.noise_error, s.confidence, s.drive_timing.name()
    );
    let head = "<tr><th>parameter</th><th>value</th><th>95 % interval</th><th>note</th></tr>";
    if !s.effects.is_empty() {
        body += "<h2>Accepted effects, in order</h2>";
        for (k, e) in s.effects.iter().enumerate() {
            let channel = e.channel.map(|c| format!(" on the {} channel", c.name())).unwrap_or_default();
            body += &format!("<h3>{}. {}{channel}</h3><p>ΔBIC {:.0}; error after {:.4}</p><table>{head}", k + 1, esc(&e.class), e.delta_bic, e.error_after);
            body += &e.intervals.iter().map(interval_row).collect::<String>();
            body += "</table>";
        }
    }
    if !s.alternatives.is_empty() {
        body += "<h2>Ambiguous: alternatives that fit alike</h2><table><tr><th>stage</th><th>chosen</th><th>alternative</th><th>ΔBIC</th><th>what tells them apart</th></tr>";
        for a in &s.alternatives {
            body += &format!("<tr><td>{}</td><td>{}</td><td>{}</td><td>{:+.1}</td><td>{}</td></tr>", a.stage, esc(&a.chosen), esc(&a.alternative), a.delta_bic, esc(&a.tell_apart));
        }
        body += "</table>";
    }
    body += &format!("<h2>Base parameters of the final model</h2><table>{head}");
    body += &s.intervals.iter().take(crate::calibration::model::BASE_PARAMETERS).map(interval_row).collect::<String>();
    body += "</table><p class=\"small\">A parameter <i>at a bound</i> ended within 0.1 % of its range's end: the data push it beyond its physical range (or to the element's absence), and its interval says only that it is not beyond the other end. <i>held</i>: not fitted. ";
    body += &format!("{}; band correlation ρ = {:.2}.</p>", esc(&s.interval_method), s.band_correlation);
    body
}

/// Every candidate of every stage, rounded.
fn candidates_section(s: &crate::calibration::Summary) -> String {
    let mut body = "<h2>Candidates</h2><table><tr><th>stage</th><th>model</th><th>error</th><th>ΔBIC vs the stage before</th><th>parameters of the added effect</th><th>status</th></tr>".to_string();
    for c in &s.candidates {
        let added = c.added().map(|a| a.params()).unwrap_or_default();
        let params: Vec<String> = added.iter().filter_map(|p| c.parameters.get(p.name).and_then(|v| v.as_f64()).map(|v| format!("{} = {} {}", p.name, num(v), p.unit))).collect();
        let status = c.rejected.as_deref().map(|r| format!("rejected: {}", esc(r))).unwrap_or_default();
        body += &format!("<tr><td>{}</td><td>{}</td><td>{:.4}</td><td>{:+.0}</td><td>{}</td><td>{status}</td></tr>", c.stage, esc(&c.name), c.error, c.delta_bic_vs_previous, esc(&params.join("; ")));
    }
    body + "</table>"
}

/// Residual per band before and after as horizontal bars (relative r.m.s. error).
fn residual_bars(s: &crate::calibration::Summary) -> String {
    let bands = |r: &crate::calibration::ResidualAnalysis| -> Vec<(String, f64)> { r.bands.iter().map(|b| (b.band.to_string(), b.relative_rms_error)).collect() };
    let (before, after) = (bands(&s.residual_before), bands(&s.residual_after));
    let largest = before.iter().chain(&after).map(|b| b.1).fold(1e-9, f64::max);
    let (row_px, width_px) = (22.0, 440.0);
    let mut svg = format!("<svg class=\"bars\" viewBox=\"0 0 640 {}\" xmlns=\"http://www.w3.org/2000/svg\" font-family=\"sans-serif\" font-size=\"12\">", 30.0 + row_px * 2.0 * before.len() as f64);
    for (k, (band, v)) in before.iter().enumerate() {
        let y = 10.0 + 2.0 * row_px * k as f64;
        let a = after.iter().find(|b| &b.0 == band).map_or(0.0, |b| b.1);
        svg += &format!("<text x=\"4\" y=\"{:.0}\">{}</text>", y + 14.0, esc(band));
        svg += &format!("<rect x=\"80\" y=\"{y:.0}\" width=\"{:.1}\" height=\"9\" fill=\"#3060c0\"/><text x=\"{:.1}\" y=\"{:.0}\">{:.1} % base</text>", width_px * v / largest, 86.0 + width_px * v / largest, y + 9.0, 100.0 * v);
        svg += &format!("<rect x=\"80\" y=\"{:.0}\" width=\"{:.1}\" height=\"9\" fill=\"#c03030\"/><text x=\"{:.1}\" y=\"{:.0}\">{:.1} % final</text>", y + 11.0, width_px * a / largest, 86.0 + width_px * a / largest, y + 20.0, 100.0 * a);
    }
    svg + "</svg>"
}

pub fn html(o: &Outcome) -> String {
    let s = &o.summary;
    let mut body = format!(
        "<h1>SeatedHuman calibration</h1><p>Subject: {:.1} kg, {:.3} m, {} posture. Records: {}.</p>",
        s.subject.mass_kg, s.subject.height_m, esc(&s.subject.posture), esc(&s.records.join(", "))
    );
    body += &decision_section(s);
    body += "<h2>Residual per band (relative r.m.s. error)</h2>";
    body += &residual_bars(s);
    body += &candidates_section(s);
    for (ri, rec) in o.records.iter().enumerate() {
        for ch in &rec.channels {
            let pick = |p: &crate::calibration::model::Prediction| crate::calibration::pick(p, &ch.name);
            let f = &rec.frequencies_hz;
            let m: Vec<(f64, f64)> = f.iter().zip(&ch.h).map(|(f, h)| (*f, h.norm())).collect();
            let series = |pred: &Vec<Vec<crate::calibration::model::Prediction>>, phase: bool| -> Vec<(f64, f64)> {
                f.iter().zip(&pred[ri]).map(|(f, p)| (*f, if phase { pick(p).arg().to_degrees() } else { pick(p).norm() })).collect()
            };
            let unit = match ch.name.as_str() {
                "sth" => "|T| [1]",
                "spine_transfer" => "|H| [1]",
                _ => "|M| [kg]",
            };
            let grey = RGBColor(150, 150, 150);
            body += &format!("<h2>{} — {}</h2>", esc(&rec.name), ch.name);
            body += &chart("modulus", unit, true, &[("measured", BLACK, m), ("default", grey, series(&o.default_prediction, false)), ("base fit", BLUE, series(&o.base.predictions, false)), ("final", RED, series(&o.selected.predictions, false))]);
            let mp: Vec<(f64, f64)> = f.iter().zip(&ch.h).map(|(f, h)| (*f, h.arg().to_degrees())).collect();
            body += &chart("phase", "phase [deg]", false, &[("measured", BLACK, mp), ("default", grey, series(&o.default_prediction, true)), ("base fit", BLUE, series(&o.base.predictions, true)), ("final", RED, series(&o.selected.predictions, true))]);
            if let Some(g) = &ch.coherence {
                body += &chart("coherence γ²", "γ²", false, &[("coherence", RGBColor(0, 128, 0), f.iter().zip(g).map(|(f, g)| (*f, *g)).collect())]);
            }
        }
    }
    body += &format!("<p class=\"small\">Metric: {}</p>", esc(&s.metric));
    let style = "body{font-family:sans-serif;max-width:980px;margin:auto;padding:0 12px}table{border-collapse:collapse;width:100%;table-layout:fixed;margin:6px 0}td,th{border:1px solid #999;padding:3px 6px;overflow-wrap:anywhere;text-align:left;font-size:13px}svg{max-width:100%;height:auto;display:block}svg.bars{max-width:640px}.decision{font-size:16px;background:#eef;padding:8px}.small{font-size:12px;color:#444}";
    format!("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>SeatedHuman calibration</title><style>{style}</style></head><body>{body}</body></html>\n")
}

/// One SVG figure (modulus above, phase below) of the first channel of a record: measured,
/// default, base fit and the selected model, e.g. for the worked example of docs/calibration-example.md.
pub fn overview_svg(o: &Outcome, record: usize) -> Option<String> {
    let rec = o.records.get(record)?;
    let ch = rec.channels.first()?;
    let pick = |p: &crate::calibration::model::Prediction| crate::calibration::pick(p, &ch.name);
    let f = &rec.frequencies_hz;
    let series = |pred: &Vec<Vec<crate::calibration::model::Prediction>>, phase: bool| -> Vec<(f64, f64)> {
        f.iter().zip(&pred[record]).map(|(f, p)| (*f, if phase { pick(p).arg().to_degrees() } else { pick(p).norm() })).collect()
    };
    let measured = |phase: bool| -> Vec<(f64, f64)> { f.iter().zip(&ch.h).map(|(f, h)| (*f, if phase { h.arg().to_degrees() } else { h.norm() })).collect() };
    let unit = match ch.name.as_str() {
        "sth" => "|T| [1]",
        "spine_transfer" => "|H| [1]",
        _ => "|M| [kg]",
    };
    let selected = format!("final: {}", if o.summary.effects.is_empty() { o.summary.effect_class.clone() } else { o.summary.effects.iter().map(|e| e.class.as_str()).collect::<Vec<_>>().join(" + ") });
    let title = format!("{} — {} modulus", rec.name, ch.name);
    let grey = RGBColor(150, 150, 150);
    let top = chart(&title, unit, true, &[("measured", BLACK, measured(false)), ("default", grey, series(&o.default_prediction, false)), ("base fit", BLUE, series(&o.base.predictions, false)), (&selected, RED, series(&o.selected.predictions, false))]);
    let bottom = chart("phase", "phase [deg]", false, &[("measured", BLACK, measured(true)), ("default", grey, series(&o.default_prediction, true)), ("base fit", BLUE, series(&o.base.predictions, true)), (&selected, RED, series(&o.selected.predictions, true))]);
    if top.is_empty() || bottom.is_empty() {
        return None;
    }
    let bottom = bottom.replacen("<svg", "<svg y=\"300\"", 1);
    Some(format!("<svg width=\"720\" height=\"600\" viewBox=\"0 0 720 600\" xmlns=\"http://www.w3.org/2000/svg\">\n{top}\n{bottom}\n</svg>\n"))
}
