id: syn-0382
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.15998701557261297, volume: 0.10245197563642042,
  height: 0.6724852071005915}
- {id: 1, label: LEG_B, length: 0.23886195700872154, volume: 0.22911135405278774,
  height: 0.24171864171864169}
- {id: 2, label: BODY, length: 0.08562480179967971, volume: 0.2144307355926909, height: 0.6238782051282051}
- {id: 3, label: LOWARM_A, length: 0.020845831265178735, volume: 0.027018585038263314,
  height: 0.4897435897435898}
- {id: 4, label: HEAD, length: 0.0796009086162504, volume: 0.10604404185538029, height: 0.8907692307692306}
- {id: 5, label: ARM_A, length: 0.1953952471018197, volume: 0.13571763235983134, height: 0.6807692307692308}
- {id: 6, label: LEG_A, length: 0.21968423863573688, volume: 0.18522567546462596,
  height: 0.23905325443786976}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
