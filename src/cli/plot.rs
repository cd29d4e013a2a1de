//! SVG plots of FRFs and time responses (plotters, SVG backend).

use super::csv_input::InputTable;
use super::{CliError, SimulationResult};
use crate::analysis::frf::FrequencyResponse;
use plotters::prelude::*;
use std::path::Path;

fn plot_error(path: &Path, e: impl std::fmt::Display) -> CliError {
    CliError::plot(path, e)
}

fn range_of(values: &[f64]) -> (f64, f64) {
    let lo = values.iter().copied().filter(|v| v.is_finite()).fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let pad = ((hi - lo) * 0.05).max(1e-9 * hi.abs().max(1.0));
    (lo - pad, hi + pad)
}

/// One panel per FRF: modulus over frequency (log axis).
pub fn frf_svg(path: &Path, responses: &[FrequencyResponse], subtitle: &str) -> Result<(), CliError> {
    let root = SVGBackend::new(path, (900, 260 * responses.len().max(1) as u32)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let panels = root.split_evenly((responses.len().max(1), 1));
    for (panel, r) in panels.iter().zip(responses) {
        let f = &r.frequencies_hz;
        let (f_lo, f_hi) = (f[0], f[f.len() - 1]);
        let modulus = r.modulus();
        let (_, y_hi) = range_of(&modulus);
        let mut chart = ChartBuilder::on(panel)
            .caption(format!("{} — {subtitle}", r.spec.description), ("sans-serif", 15))
            .margin(8)
            .x_label_area_size(30)
            .y_label_area_size(60)
            .build_cartesian_2d((f_lo..f_hi).log_scale(), 0.0..y_hi.max(1e-12))
            .map_err(|e| plot_error(path, e))?;
        chart
            .configure_mesh()
            .x_desc("frequency [Hz]")
            .y_desc(format!("|{}| [{}]", r.spec.name, r.spec.unit))
            .draw()
            .map_err(|e| plot_error(path, e))?;
        chart
            .draw_series(LineSeries::new(f.iter().copied().zip(modulus.iter().copied()), &BLUE))
            .map_err(|e| plot_error(path, e))?;
    }
    root.present().map_err(|e| plot_error(path, e))
}

/// Seat acceleration and lumbar disc forces over time.
pub fn simulation_svg(path: &Path, input: &InputTable, result: &SimulationResult, subtitle: &str) -> Result<(), CliError> {
    let root = SVGBackend::new(path, (900, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| plot_error(path, e))?;
    let (top, bottom) = root.split_vertically(300);
    let t = &result.times_s;
    let (t_lo, t_hi) = (t[0], t[t.len() - 1].max(t[0] + 1e-9));

    let seat_az = input.column("seat_az").unwrap_or(&[]).to_vec();
    let (lo, hi) = range_of(&seat_az);
    let mut chart = ChartBuilder::on(&top)
        .caption(format!("seat acceleration — {subtitle}"), ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(t_lo..t_hi, lo..hi)
        .map_err(|e| plot_error(path, e))?;
    chart.configure_mesh().x_desc("time [s]").y_desc("seat_az [m/s²]").draw().map_err(|e| plot_error(path, e))?;
    chart
        .draw_series(LineSeries::new(input.times_s.iter().copied().zip(seat_az.iter().copied()), &BLACK))
        .map_err(|e| plot_error(path, e))?;

    let names = ["L3L4_Fc", "L4L5_Fc", "L5S1_Fc", "L5S1_Fs"];
    let colors = [BLUE, GREEN, RED, MAGENTA];
    let series: Vec<(&str, Vec<f64>)> = names.iter().filter_map(|n| result.column(n).map(|c| (*n, c))).collect();
    let all: Vec<f64> = series.iter().flat_map(|(_, c)| c.iter().copied()).collect();
    let (lo, hi) = range_of(&all);
    let mut chart = ChartBuilder::on(&bottom)
        .caption("lumbar disc forces (compression Fc, anterior shear Fs)", ("sans-serif", 15))
        .margin(8)
        .x_label_area_size(30)
        .y_label_area_size(60)
        .build_cartesian_2d(t_lo..t_hi, lo..hi)
        .map_err(|e| plot_error(path, e))?;
    chart.configure_mesh().x_desc("time [s]").y_desc("force [N]").draw().map_err(|e| plot_error(path, e))?;
    for ((name, column), color) in series.iter().zip(colors) {
        chart
            .draw_series(LineSeries::new(t.iter().copied().zip(column.iter().copied()), color))
            .map_err(|e| plot_error(path, e))?
            .label(*name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], color));
    }
    chart
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()
        .map_err(|e| plot_error(path, e))?;
    root.present().map_err(|e| plot_error(path, e))
}
