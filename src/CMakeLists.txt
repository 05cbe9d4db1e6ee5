# Modules, dependencies pointing one way (design.md):
# core <- time, geodesy <- attitude <- calibration <- trial <- CLI; io, report beside, under trial.
add_subdirectory(core)
add_subdirectory(time)
add_subdirectory(geodesy)
add_subdirectory(gnss)
add_subdirectory(attitude)
add_subdirectory(calibration)
add_subdirectory(io)
add_subdirectory(report)
add_subdirectory(trial)
add_subdirectory(plan)
add_subdirectory(sim)
