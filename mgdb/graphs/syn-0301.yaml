id: syn-0301
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.1612212247123656, volume: 0.08826797904429275, height: 0.6686153846153846}
- {id: 1, label: LEG_B, length: 0.24830676954236017, volume: 0.2325765994602318, height: 0.24171864171864169}
- {id: 2, label: BODY, length: 0.0910211994043929, volume: 0.22400381012859183, height: 0.6238782051282051}
- {id: 3, label: HEAD, length: 0.08274839877668781, volume: 0.10795364343546596, height: 0.8907692307692306}
- {id: 4, label: LEG_A, length: 0.2500408410901267, volume: 0.2482933799015717, height: 0.2572649572649572}
- {id: 5, label: ARM_A, length: 0.16666156647406663, volume: 0.098904588029846, height: 0.7896551724137933}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
