"""Unit conversions for validating against the book's imperial examples (all to SI)."""

FT = 0.3048  # m per foot
INCH = 0.0254  # m per inch
LB_FORCE = 4.4482216152605  # N per pound-force
LB_MASS = 0.45359237  # kg per pound (mass)
LONG_TON = 2240.0 * LB_MASS  # kg per long ton (2240 lb) = 1016.047 kg
LONG_TON_FORCE = 2240.0 * LB_FORCE  # N per long ton-force
SLUG = LB_FORCE / FT  # kg per slug = 14.5939 kg
KNOT = 1852.0 / 3600.0  # m/s per knot (the book uses 1 knot = 1.689 ft/s)
KNOT_BOOK = 1.689 * FT  # m/s per knot as rounded in the book
G_FT = 32.2  # ft/s^2, the book's gravity
G = 9.81  # m/s^2, the project's default gravity
RHO_SEA = 1025.0  # kg/m^3, the project's default sea-water density
RHO_SEA_BOOK = 1.99  # slug/ft^3, the book's sea-water density
RHO_FRESH_BOOK = 1.9384  # slug/ft^3, fresh water at 59 F (book, Example 4.3)
