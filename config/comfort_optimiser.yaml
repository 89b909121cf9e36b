# comfort_optimiser settings. Every key is optional; override one with --set key=value.
search:                      # fhrc_core::comfort::ComfortSettings
  starts: 4                  # feasible starts of the multi-start search
  iterations: 300            # evolution-strategy (1+1)-CMA-ES steps per start
  attempts: 800              # candidates tried to find the starts
  random_attempts: 20000     # the random planner's object poses at most, also the optimisers' draws when no start is found (default 50000; fewer here so that an impossible request is refused sooner)
  region_min: [0.45, -0.45, -0.15]   # where random object poses are drawn, base, m
  region_max: [0.95, 0.45, 0.45]
# human_model_file: config/human_model.yaml       # the body model (default)
# strength_file: config/human_strength.yaml       # joint strength data: replace with your own
default_person:              # used when a request's person has height and mass 0
  height: 1.75
  mass: 75.0
  hand: right
  standing_area_min: [0.9, -0.8, -0.92]   # base; z is the floor (Baxter's pedestal feet)
  standing_area_max: [1.8, 0.8, -0.92]
max_starts: 50
max_operations: 500          # in also_stable_for
grip_limits:                 # as stability_service's (thesis 5.3)
  upper: [13.0, 40.0, 100.0, 0.5, 0.1, 0.15]
  lower: [-13.0, -40.0, -13.0, -0.5, -0.1, -0.15]
