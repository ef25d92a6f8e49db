//! The histogram of orders served per trial (the paper's Figure 4), as an SVG file.

use plotters::prelude::*;
use std::path::Path;

/// Draws `histogram` (trials that served 0, 1, 2, ... orders) into an SVG file.
pub fn histogram(histogram: &[usize], title: &str, path: &Path) -> anyhow::Result<()> {
    let root = SVGBackend::new(path, (720, 420)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e}"))?;
    let bins = histogram.len().max(1) as u32;
    let top = histogram.iter().copied().max().unwrap_or(0).max(1) as u32;
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(48)
        .build_cartesian_2d((0u32..bins - 1).into_segmented(), 0u32..top + top / 5 + 1)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .configure_mesh()
        .disable_x_mesh()
        .x_desc("orders served in a trial")
        .y_desc("trials")
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .draw_series(
            Histogram::vertical(&chart)
                .style(RGBColor(60, 110, 180).filled())
                .margin(6)
                .data(
                    histogram
                        .iter()
                        .enumerate()
                        .map(|(n, c)| (n as u32, *c as u32)),
                ),
        )
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    root.present()
        .map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))?;
    Ok(())
}

/// Draws the done rate of each GPSR category (`(category, done, total)`, in order) as
/// horizontal bars into an SVG file, the rate of all last.
pub fn done_rates(rows: &[(String, usize, usize)], title: &str, path: &Path) -> anyhow::Result<()> {
    let n = rows.len().max(1);
    let height = 120 + 26 * n as u32;
    let root = SVGBackend::new(path, (820, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| anyhow::anyhow!("{e}"))?;
    let names: Vec<String> = rows.iter().map(|(c, _, _)| c.clone()).collect();
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 20))
        .margin(16)
        .x_label_area_size(40)
        .y_label_area_size(230)
        .build_cartesian_2d(0f64..100f64, (0..n - 1).into_segmented())
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    chart
        .configure_mesh()
        .disable_y_mesh()
        .x_desc("commands done (%)")
        .y_labels(n)
        .y_label_formatter(&|v| match v {
            SegmentValue::CenterOf(i) | SegmentValue::Exact(i) => {
                names.get(*i).cloned().unwrap_or_default()
            }
            SegmentValue::Last => String::new(),
        })
        .draw()
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    let bars = rows.iter().enumerate().map(|(i, (_, done, total))| {
        let rate = 100.0 * *done as f64 / (*total).max(1) as f64;
        let colour = if i + 1 == rows.len() {
            RGBColor(40, 40, 40)
        } else {
            RGBColor(60, 110, 180)
        };
        Rectangle::new(
            [
                (0.0, SegmentValue::Exact(i)),
                (rate, SegmentValue::Exact(i + 1)),
            ],
            colour.filled(),
        )
    });
    chart
        .draw_series(bars)
        .map_err(|e| anyhow::anyhow!("{e}"))?;
    root.present()
        .map_err(|e| anyhow::anyhow!("writing {}: {e}", path.display()))?;
    Ok(())
}
