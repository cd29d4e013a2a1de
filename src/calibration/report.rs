//! Self-contained HTML report with inline SVG plots (plotters).

use super::Outcome;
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

pub fn html(o: &Outcome) -> String {
    let s = &o.summary;
    let mut body = format!(
        "<h1>SeatedHuman calibration</h1><p>Subject: {} kg, {} m, {} posture. Records: {}. Drive timing: {}.</p>\
         <table border=1 cellpadding=4><tr><th>error (default model)</th><th>error_before (base fit)</th><th>error_after</th><th>noise level</th><th>effect_class</th><th>confidence</th></tr>\
         <tr><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td>{:.4}</td><td><b>{}</b></td><td>{:.3}</td></tr></table><p>{}</p><p><small>Metric: {}</small></p>",
        s.subject.mass_kg, s.subject.height_m, esc(&s.subject.posture), esc(&s.records.join(", ")), s.drive_timing.name(),
        s.error_default, s.error_before, s.error_after, s.noise_error, esc(&s.effect_class), s.confidence, esc(&s.decision), esc(&s.metric)
    );
    body += "<h2>Candidates</h2><table border=1 cellpadding=4><tr><th>effect</th><th>error</th><th>BIC</th><th>ΔBIC vs base</th><th>parameters</th></tr>";
    body += &format!("<tr><td>base</td><td>{:.4}</td><td>{:.1}</td><td>0</td><td>{}</td></tr>", o.base.error, o.base.bic, esc(&serde_json::to_string(&o.base.parameters).unwrap_or_default()));
    for c in &s.candidates {
        body += &format!("<tr><td>{}</td><td>{:.4}</td><td>{:.1}</td><td>{:+.1}</td><td>{}</td></tr>", c.name, c.error, c.bic, c.delta_bic_vs_base, esc(&serde_json::to_string(&c.parameters).unwrap_or_default()));
    }
    body += "</table>";
    body += &format!("<h2>Residual of the base fit</h2><pre>{}</pre>", esc(&serde_json::to_string_pretty(&s.residual_before).unwrap_or_default()));
    for (ri, rec) in o.records.iter().enumerate() {
        for ch in &rec.channels {
            let pick = |p: &super::model::Prediction| super::pick(p, &ch.name);
            let f = &rec.frequencies_hz;
            let m: Vec<(f64, f64)> = f.iter().zip(&ch.h).map(|(f, h)| (*f, h.norm())).collect();
            let series = |pred: &Vec<Vec<super::model::Prediction>>, phase: bool| -> Vec<(f64, f64)> {
                f.iter().zip(&pred[ri]).map(|(f, p)| (*f, if phase { pick(p).arg().to_degrees() } else { pick(p).norm() })).collect()
            };
            let unit = match ch.name.as_str() {
                "sth" => "|T| [1]",
                "spine_transfer" => "|H| [1]",
                _ => "|M| [kg]",
            };
            body += &format!("<h2>{} — {}</h2>", esc(&rec.name), ch.name);
            body += &chart("modulus", unit, true, &[("measured", BLACK, m), ("default", RGBColor(150, 150, 150), series(&o.default_prediction, false)), ("base fit", BLUE, series(&o.base.predictions, false)), ("selected", RED, series(&o.selected.predictions, false))]);
            let mp: Vec<(f64, f64)> = f.iter().zip(&ch.h).map(|(f, h)| (*f, h.arg().to_degrees())).collect();
            body += &chart("phase", "phase [deg]", false, &[("measured", BLACK, mp), ("base fit", BLUE, series(&o.base.predictions, true)), ("selected", RED, series(&o.selected.predictions, true))]);
            let res = |pred: &Vec<Vec<super::model::Prediction>>| -> Vec<(f64, f64)> {
                f.iter().zip(&pred[ri]).zip(&ch.h).map(|((f, p), h)| (*f, ((pick(p) - h) / h.norm().max(1e-12)).norm())).collect()
            };
            body += &chart("relative residual |H_model − H_meas| / |H_meas|", "[1]", true, &[("base fit", BLUE, res(&o.base.predictions)), ("selected", RED, res(&o.selected.predictions))]);
            if let Some(g) = &ch.coherence {
                body += &chart("coherence γ²", "γ²", false, &[("coherence", RGBColor(0, 128, 0), f.iter().zip(g).map(|(f, g)| (*f, *g)).collect())]);
            }
        }
    }
    format!("<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>SeatedHuman calibration</title></head><body style=\"font-family:sans-serif\">{body}</body></html>\n")
}

/// One SVG figure (modulus above, phase below) of the first channel of a record: measured,
/// default, base fit and the selected model, e.g. for the worked example of docs/calibration-example.md.
pub fn overview_svg(o: &Outcome, record: usize) -> Option<String> {
    let rec = o.records.get(record)?;
    let ch = rec.channels.first()?;
    let pick = |p: &super::model::Prediction| super::pick(p, &ch.name);
    let f = &rec.frequencies_hz;
    let series = |pred: &Vec<Vec<super::model::Prediction>>, phase: bool| -> Vec<(f64, f64)> {
        f.iter().zip(&pred[record]).map(|(f, p)| (*f, if phase { pick(p).arg().to_degrees() } else { pick(p).norm() })).collect()
    };
    let measured = |phase: bool| -> Vec<(f64, f64)> { f.iter().zip(&ch.h).map(|(f, h)| (*f, if phase { h.arg().to_degrees() } else { h.norm() })).collect() };
    let unit = match ch.name.as_str() {
        "sth" => "|T| [1]",
        "spine_transfer" => "|H| [1]",
        _ => "|M| [kg]",
    };
    let selected = format!("selected: {}", o.summary.effect_class);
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
