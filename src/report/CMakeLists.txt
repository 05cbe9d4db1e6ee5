attcal_module(report
  SOURCES
    attitude_csv.cpp
    summary.cpp
    comparison_report.cpp
    reference_report.cpp
    reference_html.cpp
    diagnostics_report.cpp
    motion_report.cpp
    display_series.cpp
    svg_chart.cpp
    trial_figures.cpp
    histogram.cpp
    report_assets.cpp
    html_writer.cpp
    html_sections.cpp
    html_report.cpp
  DEPS attcal::io attcal::calibration attcal::attitude attcal::time attcal::core nlohmann_json::nlohmann_json
  PRIVATE_DEPS fmt::fmt)
