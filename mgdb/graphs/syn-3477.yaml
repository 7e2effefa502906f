id: syn-3477
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22765319220869287, volume: 0.09980027839980633,
  height: 0.7568049977688532}
- {id: 1, label: BODY, length: 0.024017900052793244, volume: 0.022695636385644254,
  height: 0.7710843373493976}
- {id: 2, label: HEAD_UPARM, length: 0.13830558251721836, volume: 0.15820371603219754,
  height: 0.8915662650602408}
- {id: 3, label: BODY_LEGS, length: 0.4730857642145438, volume: 0.6293651273981723,
  height: 0.35719347980155924}
- {id: 4, label: ARM_A, length: 0.13693756100675164, volume: 0.08993524178417964,
  height: 0.7165131112686037}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
