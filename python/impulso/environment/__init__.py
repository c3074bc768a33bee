"""The Earth the vehicle moves about, as the compiler prepares it for the core (docs/models.md,
"Time and Earth orientation"): time scales and leap seconds, Earth orientation parameters from
an IERS file, the IAU 2006/2000A tables the core interpolates, and TEME (the frame of TLEs) to
GCRF. pyerfa (the IAU's SOFA library, as ERFA) does the astronomy; nothing here runs per step.
"""
