id: syn-1128
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.08206578410993401, volume: 0.02205177372962608, height: 0.8084291187739463}
- {id: 1, label: ARM_B, length: 0.08619855959418055, volume: 0.09256515296783754,
  height: 0.724648786717752}
- {id: 2, label: LOWARM_A, length: 0.08226008543175911, volume: 0.04427786978122549,
  height: 0.8419540229885056}
- {id: 3, label: LEG_B, length: 0.2059685317190831, volume: 0.2298439815218339, height: 0.3490847169008089}
- {id: 4, label: HEAD, length: 0.0712692463626182, volume: 0.07975246230279788, height: 0.7695254936634248}
- {id: 5, label: LOWBODY, length: 0.07181463268315047, volume: 0.1824283099450885,
  height: 0.5747126436781609}
- {id: 6, label: LEG_A, length: 0.22552954017143292, volume: 0.24945524274383338,
  height: 0.23124733929331617}
- {id: 7, label: BODY, length: 0.016924067815777447, volume: 0.012987012987012988,
  height: 0.6781609195402298}
- {id: 8, label: ARM_A, length: 0.1579695521120642, volume: 0.08663819402074437, height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 7]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 7]
- [7, 8]
