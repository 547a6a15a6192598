"""flightdyn: linear aircraft dynamic stability for teaching.

Follows the course notes chapter "Dynamic Stability": standard atmosphere,
aircraft data, dimensional derivatives (Tables 5.1, 5.2), plant matrices
(Eqs. 5.41-5.47, 5.82-5.86), modes and their approximations. Units are the
notes' own: ft, s, slug, lbf, rad.

>>> import flightdyn as fd
>>> fc = fd.load_aircraft("b747").condition(2)
>>> [m.name for m in fd.modes(fd.longitudinal(fc))]
['short period', 'phugoid']
"""

from .aircraft import (
    COEFFICIENTS,
    LATERAL_COEFFICIENTS,
    LONGITUDINAL_COEFFICIENTS,
    Aircraft,
    FlightCondition,
    available_aircraft,
    load_aircraft,
)
from .approximations import (
    Approximation,
    BairstowFactors,
    Comparison,
    ComparisonTable,
    approximation_table,
    bairstow,
    bairstow_factors,
    compare,
    dutch_roll_approximation,
    lanchester_phugoid,
    phugoid_approximation,
    roll_approximation,
    short_period_approximation,
    spiral_approximation,
    spiral_boundary,
)
from .atmosphere import G0, Atmosphere, atmosphere
from .control import (
    WASHOUT,
    FrequencyResponse,
    TransferFunction,
    closed_loop_levels,
    closed_loop_modes,
    doublet_response,
    feedback,
    frequency_response,
    gain_critical_values,
    gain_for_damping,
    gain_for_level,
    gain_locus,
    pulse_response,
    short_period_plant,
    step_response,
    transfer_function,
)
from .derivatives import DERIVATIVE_UNITS, Derivatives, as_derivatives, dimensional_derivatives
from .errors import DataError, FlightdynError, InputError
from .flightpath import KINEMATIC_STATES, FlightPath, flight_path, flight_path_plant, mode_span
from .flying_qualities import (
    BEYOND_LEVEL_3,
    Criterion,
    FlyingQualities,
    LevelBoundary,
    LevelMap,
    control_anticipation_parameter,
    flying_qualities,
    flying_qualities_map,
    format_criteria_table,
    format_level_summary,
    level_boundaries,
    load_criteria,
    rate_mode,
)
from .loci import (
    PARAMETERS,
    CriticalValue,
    Locus,
    condition_at,
    critical_events,
    critical_values,
    event_function,
    refine_root,
    sweep,
    track_roots,
    tracked_modes,
    tracked_names,
)
from .modal import (
    NEUTRAL_TOL,
    PAIR_RTOL,
    Mode,
    characteristic_polynomial,
    classify_roots,
    cycles_to_damp,
    damping_case,
    damping_ratio_and_frequency,
    eigen,
    find_mode,
    mode_from_eigenvalue,
    mode_roots,
    mode_vector,
    modes,
    neutral_modes,
    period,
    second_order_roots,
    time_to_damp,
    unstable_modes,
    unstable_text,
)
from .phasors import Phasor, lag_deg, phasor
from .regions import LevelRegionSet, cap_region_vertices, level_region_vertices, level_regions
from .report import (
    ModeTable,
    format_comparisons,
    format_condition_modes,
    format_condition_table,
    format_derivatives,
    format_matrix,
    format_mode_table,
    format_polynomial,
    format_roots,
    mode_table_html,
    modes_json,
)
from .response import (
    ModalExpansion,
    Response,
    doublet_input,
    forced_response,
    free_response,
    modal_expansion,
    mode_initial_condition,
    pulse_input,
    simulate,
    spring_mass_damper_family,
    spring_mass_damper_response,
    step_input,
    unit_perturbation,
)
from .scaling import (
    SCALED_MODES,
    NormalisedRoots,
    ScalingLaw,
    format_aircraft_modes,
    format_airplanes,
    format_normalised_roots,
    format_scaling_laws,
    normalised_roots,
    scaling_laws,
)
from .statespace import (
    STATE_ALIASES,
    StateSpace,
    as_state_space,
    lateral,
    lateral_implicit,
    longitudinal,
    longitudinal_implicit,
    spring_mass_damper,
    state_conversion,
)

__version__ = "0.1.0"


def __getattr__(name):
    # fd.plotting (matplotlib) and fd.explorers (ipywidgets, matplotlib) are imported
    # when first used, so the command line and the compute API stay light
    if name in ("plotting", "explorers"):
        import importlib

        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'flightdyn' has no attribute {name!r}")

__all__ = [
    # data and atmosphere
    "G0", "Atmosphere", "atmosphere",
    "COEFFICIENTS", "LONGITUDINAL_COEFFICIENTS", "LATERAL_COEFFICIENTS",
    "Aircraft", "FlightCondition", "available_aircraft", "load_aircraft",
    # derivatives and plants
    "DERIVATIVE_UNITS", "Derivatives", "dimensional_derivatives", "as_derivatives",
    "StateSpace", "longitudinal", "lateral", "longitudinal_implicit", "lateral_implicit",
    "spring_mass_damper",
    # modes
    "Mode", "modes", "mode_from_eigenvalue", "characteristic_polynomial", "eigen",
    "damping_ratio_and_frequency", "second_order_roots", "period", "time_to_damp",
    "cycles_to_damp", "damping_case",
    "classify_roots", "PAIR_RTOL", "NEUTRAL_TOL", "mode_roots", "unstable_modes", "unstable_text",
    "neutral_modes", "find_mode", "mode_vector",
    "STATE_ALIASES", "state_conversion", "as_state_space",
    # approximations
    "Approximation", "Comparison", "ComparisonTable", "short_period_approximation",
    "phugoid_approximation",
    "lanchester_phugoid", "roll_approximation", "spiral_approximation",
    "dutch_roll_approximation", "bairstow", "BairstowFactors", "bairstow_factors",
    "spiral_boundary", "compare", "approximation_table",
    # time responses and phasors
    "Response", "ModalExpansion", "free_response", "simulate", "forced_response",
    "step_input", "pulse_input", "doublet_input", "modal_expansion", "mode_initial_condition",
    "unit_perturbation", "spring_mass_damper_response", "spring_mass_damper_family",
    "Phasor", "phasor", "lag_deg",
    # parameter loci
    "PARAMETERS", "Locus", "CriticalValue", "sweep", "critical_values", "tracked_modes",
    "track_roots", "tracked_names", "condition_at", "event_function", "refine_root",
    "critical_events",
    # flying qualities (MIL-F-8785C levels)
    "flying_qualities", "flying_qualities_map", "level_boundaries", "rate_mode",
    "load_criteria", "format_criteria_table", "format_level_summary", "FlyingQualities",
    "Criterion", "LevelMap", "LevelBoundary", "BEYOND_LEVEL_3",
    "control_anticipation_parameter",
    "LevelRegionSet", "level_regions", "level_region_vertices", "cap_region_vertices",
    # comparing airplanes: scaling laws of the modes
    "ScalingLaw", "NormalisedRoots", "SCALED_MODES", "scaling_laws", "normalised_roots",
    "format_scaling_laws", "format_aircraft_modes", "format_airplanes",
    "format_normalised_roots",
    # flight paths: where the airplane goes in each mode
    "FlightPath", "flight_path", "flight_path_plant", "mode_span", "KINEMATIC_STATES",
    # control inputs, transfer functions, feedback
    "TransferFunction", "FrequencyResponse", "transfer_function", "frequency_response",
    "step_response", "pulse_response", "doublet_response", "feedback", "gain_locus",
    "gain_critical_values", "gain_for_damping", "closed_loop_modes", "closed_loop_levels",
    "gain_for_level", "short_period_plant",
    "WASHOUT",
    # (fd.plotting and fd.explorers are imported on first use, by __getattr__: they need
    # matplotlib and ipywidgets, so they are not in __all__ and `import *` loads neither)
    # text output
    "format_matrix", "format_polynomial", "format_roots", "format_mode_table",
    "mode_table_html", "modes_json", "ModeTable",
    "format_condition_table", "format_condition_modes", "format_comparisons", "format_derivatives",
    # errors
    "FlightdynError", "DataError", "InputError",
    "__version__",
]
