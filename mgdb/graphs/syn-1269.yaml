id: syn-1269
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.21641924034595367, volume: 0.21319885227371538,
  height: 0.40965250965250966}
- {id: 1, label: BODY, length: 0.08171852687019802, volume: 0.13868359273106687, height: 0.6761261261261262}
- {id: 2, label: ARM_B, length: 0.1576494989740355, volume: 0.11216415963829232, height: 0.6844031531531531}
- {id: 3, label: LOWBODY, length: 0.012930157399278032, volume: 0.014520476480306061,
  height: 0.5675675675675675}
- {id: 4, label: HEAD, length: 0.09368449193963606, volume: 0.1445961220763412, height: 0.8914944356120825}
- {id: 5, label: ARM_A, length: 0.1996741767374759, volume: 0.1638987914094427, height: 0.7213349713349713}
- {id: 6, label: LEG_A, length: 0.23792390773342276, volume: 0.21293800539083557,
  height: 0.26504914004914004}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
