"""The layout of a landslide result file (RESULT.h5): the names of the solver's
solver/io/result_layout.hpp, which writes and reads it, spelled the Python way
(kAttrFormatVersion is ATTR_FORMAT_VERSION). tests/python_client/test_result_layout.py checks
that the two say the same; read result files with these names, not with literals.

    /                        ATTR_*: format, solver, scenario, the run's totals, numerics
    /gauges/<name>/t, /eta   attributes x, max_crest, sustained_crest, min_trough, arrival_time,
                             arrival_threshold, units
    /probes/<name>/t, /value value: samples x columns (1-D for one column); attributes units,
                             columns (the column names, LIST_SEPARATOR between them)
    /snapshots/<k>           an external link to /particles in snapshot k's own file
"""

RESULT_FORMAT = "landslide-result/1"

# Attributes of the root group.
ATTR_FORMAT_VERSION = "format_version"
ATTR_SOLVER_VERSION = "solver_version"
ATTR_SCENARIO = "scenario"
ATTR_SCENARIO_NAME = "scenario_name"
ATTR_CREATED = "created"
ATTR_STATUS = "status"
ATTR_WALL_SECONDS = "wall_seconds"
ATTR_STEPS = "steps"
ATTR_SIMULATED_TIME = "simulated_time"
ATTR_PARTICLES = "particles"
ATTR_WATER_PARTICLES = "water_particles"
ATTR_LOST_PARTICLES = "lost_particles"
ATTR_WATER_DRAINED = "water_drained"
ATTR_PARTICLE_STEPS_PER_SECOND = "particle_steps_per_second"
ATTR_PHYSICS = "physics"
ATTR_KERNEL = "kernel"
ATTR_INTEGRATOR = "integrator"
ATTR_DX = "dx"
ATTR_SMOOTHING_LENGTH = "smoothing_length"
ATTR_SOUND_SPEED = "sound_speed"
ATTR_STILL_WATER_LEVEL = "still_water_level"

STATUS_COMPLETED = "completed"
STATUS_STOPPED = "stopped"

# Groups of the root, one subgroup per series (named as the scene names it) or snapshot (k).
GROUP_GAUGES = "gauges"
GROUP_PROBES = "probes"
GROUP_SNAPSHOTS = "snapshots"

# Datasets of a series.
DATASET_TIME = "t"
DATASET_ETA = "eta"
DATASET_VALUE = "value"

# Attributes of a series.
ATTR_X = "x"
ATTR_MAX_CREST = "max_crest"
ATTR_SUSTAINED_CREST = "sustained_crest"
ATTR_MIN_TROUGH = "min_trough"
ATTR_ARRIVAL_TIME = "arrival_time"
ATTR_ARRIVAL_THRESHOLD = "arrival_threshold"
ATTR_UNITS = "units"
ATTR_COLUMNS = "columns"

LIST_SEPARATOR = "; "

# A snapshot file.
GROUP_PARTICLES = "particles"
ATTR_TIME = "time"
ATTR_STEP = "step"
