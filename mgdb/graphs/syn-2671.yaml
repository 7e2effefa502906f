id: syn-2671
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.25777174044250684, volume: 0.09701265822784812,
  height: 0.8288461538461538}
- {id: 1, label: BODY_LEGS, length: 0.4043983293077935, volume: 0.7080506329113925,
  height: 0.33689167974882256}
- {id: 2, label: UNLABELED, length: 0.01963358890213782, volume: 0.009620253164556964,
  height: 0.7264957264957265}
- {id: 3, label: HEAD, length: 0.09848935500017367, volume: 0.10440506329113926, height: 0.8292124542124543}
- {id: 4, label: ARM_A, length: 0.21970698634738822, volume: 0.0809113924050633, height: 0.6726495726495727}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
