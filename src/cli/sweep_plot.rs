//! The plot of a `seated-human sweep` (plotters, SVG).

use super::CliError;
use crate::studies::sweep::Row;

/// SVG plot like Gągorowski's figure 3: Wk-weighted r.m.s. of head, torso, pelvis and seat vs
/// seat stiffness (first road class / speed / subject of the rows).
pub fn plot_svg(rows: &[Row], path: &std::path::Path) -> Result<(), CliError> {
    use plotters::prelude::*;
    let Some(first) = rows.first() else { return Err(CliError::failed("no rows to plot")) };
    let same = |r: &&Row| {
        let (a, b) = (&r.point, &first.point);
        a.road_class == b.road_class && a.speed == b.speed && a.body_mass == b.body_mass && a.seat_damping == b.seat_damping && a.posture == b.posture && a.body_height == b.body_height
    };
    let mut selected: Vec<&Row> = rows.iter().filter(same).collect();
    selected.sort_by(|a, b| a.point.seat_stiffness.total_cmp(&b.point.seat_stiffness));
    let series: [(&str, fn(&Row) -> f64, RGBColor); 4] = [
        ("head", |r| r.head_awz, RED),
        ("torso", |r| r.torso_awz, BLUE),
        ("pelvis", |r| r.pelvis_awz, GREEN),
        ("seat", |r| r.seat_awz, BLACK),
    ];
    let kmin = selected.first().unwrap().point.seat_stiffness / 1e3;
    let kmax = (selected.last().unwrap().point.seat_stiffness / 1e3).max(kmin + 1.0);
    let ymax = selected.iter().flat_map(|r| series.iter().map(move |s| (s.1)(r))).fold(0.0f64, f64::max) * 1.1 + 1e-9;
    let root = SVGBackend::new(path, (800, 500)).into_drawing_area();
    let e = |e: &dyn std::fmt::Display| CliError::failed(e);
    root.fill(&WHITE).map_err(|x| e(&x))?;
    let p = &first.point;
    let title = format!("Wk-weighted rms, road class {}, {} m/s, {} kg, c = {} N·s/m", p.road_class, p.speed, p.body_mass, p.seat_damping);
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 18))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(kmin..kmax, 0.0..ymax)
        .map_err(|x| e(&x))?;
    chart.configure_mesh().x_desc("seat stiffness k [kN/m]").y_desc("a_wz [m/s²]").draw().map_err(|x| e(&x))?;
    for (name, f, color) in series {
        let pts: Vec<(f64, f64)> = selected.iter().map(|r| (r.point.seat_stiffness / 1e3, f(r))).collect();
        chart
            .draw_series(LineSeries::new(pts, color))
            .map_err(|x| e(&x))?
            .label(name)
            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], color));
    }
    chart.configure_series_labels().background_style(WHITE).border_style(BLACK).draw().map_err(|x| e(&x))?;
    root.present().map_err(|x| e(&x))?;
    Ok(())
}
