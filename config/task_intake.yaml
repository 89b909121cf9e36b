# task_intake settings. Every key is optional; override one with --set key=value.
limits:
  max_operations: 2000      # more operations than this: REJECTED, ERROR_TOO_MANY_OPERATIONS
  max_dimension: 3.0        # m, largest object dimension
  max_mass: 20.0            # kg
  surface_tolerance: 0.005  # m, how far an operation pose may be from the object's surface
  max_force: 1000.0         # N, largest model force
history: 1000               # accepted tasks kept in memory and on disk
store_dir: ""               # empty: $FHRC_STATE_DIR/tasks, else .fhrc/tasks
operations_file: ""         # empty: config/operations.yaml
