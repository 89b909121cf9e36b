# task_console settings. Every key is optional; override one with --set key=value.
bind_address: 127.0.0.1      # the web page's address; keep it on loopback unless the cell's network is trusted
port: 8080                   # open http://127.0.0.1:8080 ; 0 picks a free port (printed at start)
operations_file: ""          # the operation models the page starts from; empty: config/operations.yaml
expert_models_file: ""       # where expert mode saves edited models; empty: config/operations.expert.yaml
max_operations: 200          # most operations one drawn task may have
cut_spacing: 0.04            # m between the cutting operations of a cut drawn without a count
status_timeout: 5.0          # s to wait for task_intake's verdict on a published task
discovery_timeout: 5.0       # s for /fhrc/plan or /fhrc/execute_plan to appear
plan_timeout: 300.0          # s a plan may take
execute_timeout: 3600.0      # s an execution may take, the person's work included
availability_period: 1.0     # s between refreshes of which nodes are running
