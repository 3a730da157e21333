//! `glint report --quick` writes its Markdown, CSV and PNG; every row has finite numbers, each scene has a Pareto
//! front, and the error against the exact reference falls as the tessellation rises for Gouraud and Phong.

use std::collections::BTreeMap;
use std::process::Command;

/// One CSV row, by column name.
type Row = BTreeMap<String, String>;

/// Runs `glint report --quick` into a folder it makes inside a fresh temporary folder `glint-report-…`; returns
/// that temporary folder (removed, with the report, when dropped: keep it while the report is read), the report's
/// folder and the rows of its CSV.
fn run_quick_report() -> (tempfile::TempDir, std::path::PathBuf, Vec<Row>) {
    let tmp = tempfile::Builder::new().prefix("glint-report-").tempdir().unwrap();
    let dir = tmp.path().join("report"); // not there yet: the CLI makes it
    let output = Command::new(env!("CARGO_BIN_EXE_glint"))
        .args(["report", "--quick", "--out"])
        .arg(&dir)
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let csv = std::fs::read_to_string(dir.join("speed_vs_error.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows = lines
        .map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            assert_eq!(cells.len(), header.len(), "{line}");
            header
                .iter()
                .zip(cells)
                .map(|(h, c)| (h.to_string(), c.to_string()))
                .collect()
        })
        .collect();
    (tmp, dir, rows)
}

fn number(row: &Row, column: &str) -> f64 {
    row[column].parse().unwrap_or(f64::NAN)
}

#[test]
fn quick_report_writes_finite_rows_a_pareto_front_and_error_that_falls_with_tessellation() {
    let (_tmp, dir, rows) = run_quick_report();
    for file in ["speed_vs_error.md", "speed_vs_error.csv", "speed_vs_error.png"] {
        let bytes = std::fs::metadata(dir.join(file)).map(|m| m.len()).unwrap_or(0);
        assert!(bytes > 100, "{file} written ({bytes} bytes)");
    }
    let plot = image::open(dir.join("speed_vs_error.png")).unwrap();
    assert!(plot.width() > 600 && plot.height() > 300);
    check_scene_costs_and_precision(&dir);
    check_texture_filtering(&dir);
    check_error_bounded_detail(&dir);
    let markdown = std::fs::read_to_string(dir.join("speed_vs_error.md")).unwrap();
    assert!(markdown.contains("p99 ≤ 2/255 on the sphere"), "{markdown}");

    assert_eq!(rows.len(), 2 * 3 * 3, "two scenes × three modes × three tessellations");
    for row in &rows {
        for column in [
            "triangles",
            "frame_ms",
            "rmse",
            "p99",
            "max",
            "share_over_2",
            "compared_px",
            "missed_share",
        ] {
            let v = number(row, column);
            assert!(v.is_finite() && v >= 0.0, "{column} = {:?} in {row:?}", row[column]);
        }
        assert!(
            number(row, "frame_ms") > 0.0 && number(row, "compared_px") > 500.0,
            "{row:?}"
        );
    }
    for shape in ["sphere", "torus"] {
        let of_shape: Vec<&Row> = rows.iter().filter(|r| r["shape"] == shape).collect();
        assert!(
            of_shape.iter().any(|r| r["pareto"] == "true"),
            "{shape}: the Pareto front is not empty"
        );
        for mode in ["gouraud", "phong"] {
            let mut series: Vec<(f64, f64)> = of_shape
                .iter()
                .filter(|r| r["mode"] == mode)
                .map(|r| (number(r, "triangles"), number(r, "rmse")))
                .collect();
            series.sort_by(|a, b| a.0.total_cmp(&b.0));
            assert_eq!(series.len(), 3);
            for pair in series.windows(2) {
                assert!(
                    pair[1].1 < pair[0].1,
                    "{shape} {mode}: error falls as tessellation rises: {series:?}"
                );
            }
        }
    }
}

/// The second file: unused features measured, and the precision table showing glint's f64 model-view holding where
/// the naive f32 pipeline breaks down.
fn check_scene_costs_and_precision(dir: &std::path::Path) {
    let text = std::fs::read_to_string(dir.join("scene_costs_and_precision.md")).unwrap();
    let cells = |prefix: &str| -> Vec<f64> {
        let line = text
            .lines()
            .find(|l| l.starts_with(prefix))
            .unwrap_or_else(|| panic!("no row {prefix:?}"));
        line.split('|').skip(2).filter_map(|c| c.trim().parse().ok()).collect()
    };
    let off = cells("| 64 point lights, 63 switched off |");
    assert_eq!(off[0], 1.0, "switched-off lights are not evaluated");
    assert!(off.iter().all(|v| v.is_finite()));
    let near = cells("| 10^0 |");
    let far = cells("| 10^8 |");
    assert!(
        far[1] <= 1.0 && near[1] <= 1.0,
        "glint keeps its error at 10^8: {far:?}"
    );
    assert!(far[3] > 20.0, "the naive f32 pipeline fails at 10^8: {far:?}");
}

/// The third file: mipmaps cut the error against the supersampled truth, and the GPU follows the sampling rule.
fn check_texture_filtering(dir: &std::path::Path) {
    let text = std::fs::read_to_string(dir.join("texture_filtering.md")).unwrap();
    let cells = |prefix: &str| -> Vec<f64> {
        let line = text
            .lines()
            .find(|l| l.starts_with(prefix))
            .unwrap_or_else(|| panic!("no row {prefix:?}"));
        line.split('|')
            .skip(2)
            .filter_map(|c| c.trim().split(',').next()?.trim().parse().ok())
            .collect()
    };
    let nearest = cells("| level 0, nearest |");
    let trilinear = cells("| trilinear |");
    assert!(nearest.len() >= 5 && trilinear.len() >= 5, "{text}");
    assert!(
        trilinear[1] < 0.6 * nearest[1],
        "mipmaps reduce aliasing: RMSE {} against {}",
        trilinear[1],
        nearest[1]
    );
    assert!(
        trilinear[4] <= 6.0 && nearest[4] <= 1.0,
        "GPU against its reference: {text}"
    );
}

/// Each `MaxError` row whose bound every primitive meets measures within it, and a looser bound draws no more
/// triangles than a tighter one.
fn check_error_bounded_detail(dir: &std::path::Path) {
    let text = std::fs::read_to_string(dir.join("error_bounded_detail.md")).unwrap();
    // The quick report measures Phong only.
    let section = text
        .split("## ")
        .find(|s| s.starts_with("phong"))
        .unwrap_or_else(|| panic!("no phong section: {text}"));
    let mut triangles = Vec::new();
    for steps in [1.0, 2.0, 4.0] {
        let prefix = format!("| MaxError({steps}/255) |");
        let line = section
            .lines()
            .find(|l| l.starts_with(&prefix))
            .unwrap_or_else(|| panic!("no row {prefix:?}: {section}"));
        let cells: Vec<f64> = line.split('|').skip(2).filter_map(|c| c.trim().parse().ok()).collect();
        let [count, ms, max, _p99, unmet] = cells[..] else {
            panic!("{line}")
        };
        assert!(ms.is_finite() && ms > 0.0, "{line}");
        if unmet == 0.0 {
            assert!(max <= steps, "{line}");
        }
        triangles.push(count);
    }
    assert!(triangles.windows(2).all(|w| w[0] >= w[1]), "{triangles:?}");
}
