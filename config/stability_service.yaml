# stability_service settings. Every key is optional; override one with --set key=value.
max_configurations: 20000   # per request
max_operations: 2000        # per request
max_entries: 4096           # configurations x operations per request: keeps the reply under 60 KB
                            # (fhrc_ros::stability_client sends bigger batches in chunks)
# threads: 2                # worker threads per request, each a share of the operations (default: all cores)
grip_limits:                # thesis 5.3: Baxter's electric grippers on foam boards, gripper frame
  upper: [13.0, 40.0, 100.0, 0.5, 0.1, 0.15]      # [Px, Py, Pz (palm push), Rx, Ry, Rz], N and N m
  lower: [-13.0, -40.0, -13.0, -0.5, -0.1, -0.15]
