# The faults of the robustness target (docs/faults.md): probabilities per call.
perception_miss: 0.2  # per detection
ik_failure: 0.1       # per arm motion
grasp_slip: 0.05      # per grasp
seed: 1
