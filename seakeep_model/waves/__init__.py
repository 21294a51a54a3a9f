"""seakeep_model.waves: regular waves, dispersion, encounter, spectra, spreading, statistics,
and the seeded synthesis of irregular seas (reproduced exactly by fmu_src/sk_waves.c).

Modules: `dispersion` (w^2 = g k tanh kh, celerity, group velocity, conversions),
`regular` (RegularWave: elevation, particle motion, pressure, energy; standing waves),
`encounter` (w_e, its inverse with the following-sea fold, encounter spectrum),
`spectra` (PM, ITTC/Bretschneider, ISSC, JONSWAP), `statistics` (moments, Hs, Tz, T1,
bandwidth, Rayleigh), `spreading` (cos-2s), `rng` (SplitMix64), `synthesis` (components,
elevation time series). All SI; headings in degrees, mu = 180 head seas.
"""

from seakeep_model.waves.dispersion import (
    angular_frequency,
    depth_regime,
    group_velocity,
    period_from_wavelength,
    phase_velocity,
    wave_number,
    wavelength,
    wavelength_from_period,
)
from seakeep_model.waves.encounter import (
    encounter_derivative,
    encounter_frequency,
    encounter_period,
    encounter_spectral_moments,
    encounter_spectrum,
    heading_for_encounter_frequency,
    max_encounter_frequency,
    wave_frequencies_for_encounter,
)
from seakeep_model.waves.regular import (
    RegularWave,
    add_harmonics,
    energy_density,
    standing_wave,
    superpose,
)
from seakeep_model.waves.rng import SplitMix64
from seakeep_model.waves.spectra import (
    SPECTRUM_CODES,
    bretschneider,
    fully_developed_peak_period,
    issc,
    ittc,
    jonswap,
    jonswap_normalisation,
    pierson_moskowitz,
    spectrum,
    spectrum_function,
)
from seakeep_model.waves.spreading import cos2s, cos2s_normalisation
from seakeep_model.waves.statistics import (
    SeaStateStatistics,
    band_spectral_density,
    bandwidth,
    mean_period,
    rayleigh_exceedance,
    rayleigh_expected_max,
    rayleigh_mean_of_highest,
    rayleigh_most_probable_max,
    rayleigh_pdf,
    sea_state_statistics,
    significant_height,
    spectral_moments,
    zero_crossing_period,
)
from seakeep_model.waves.synthesis import (
    WaveComponents,
    elevation,
    elevation_derivatives,
    elevation_earth,
    synthesize_components,
)

__all__ = [
    "SPECTRUM_CODES", "RegularWave", "SeaStateStatistics", "SplitMix64", "WaveComponents",
    "add_harmonics", "angular_frequency", "band_spectral_density", "bandwidth", "bretschneider",
    "cos2s",
    "cos2s_normalisation", "depth_regime", "elevation", "elevation_derivatives",
    "elevation_earth", "encounter_derivative",
    "encounter_frequency", "encounter_period", "encounter_spectral_moments",
    "encounter_spectrum", "energy_density",
    "fully_developed_peak_period", "group_velocity", "heading_for_encounter_frequency", "issc",
    "ittc", "jonswap", "jonswap_normalisation", "max_encounter_frequency", "mean_period",
    "period_from_wavelength", "phase_velocity", "pierson_moskowitz", "rayleigh_exceedance",
    "rayleigh_expected_max", "rayleigh_mean_of_highest", "rayleigh_most_probable_max",
    "rayleigh_pdf", "sea_state_statistics", "significant_height", "spectral_moments",
    "spectrum", "spectrum_function", "standing_wave", "superpose", "synthesize_components",
    "wave_frequencies_for_encounter", "wave_number", "wavelength", "wavelength_from_period",
    "zero_crossing_period",
]
