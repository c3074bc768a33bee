"""What a scenario or a run means: the thruster layout's authority (layout), burn planning
(burn_plan), the analytic post-impulse orbit (maneuver), orbital lifetime (lifetime) and the
validation cases (validation). Built on the engine and the results."""
