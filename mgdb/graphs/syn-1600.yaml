id: syn-1600
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: LEG_B, length: 0.25976686580968217, volume: 0.27958015267175573,
  height: 0.27809114513385264}
- {id: 1, label: ARM_B, length: 0.1973607528804287, volume: 0.11177753544165757, height: 0.7921031426269138}
- {id: 2, label: HEAD, length: 0.07391084716069174, volume: 0.11518538713195202, height: 0.9106327462491844}
- {id: 3, label: LOWBODY, length: 0.059386018076513586, volume: 0.13317884405670666,
  height: 0.6977999169779991}
- {id: 4, label: BODY, length: 0.02126593543360553, volume: 0.02930752453653217, height: 0.7899543378995434}
- {id: 5, label: LEG_A, length: 0.2129517488719065, volume: 0.2584514721919302, height: 0.5007990867579909}
- {id: 6, label: ARM_A, length: 0.17535783176717165, volume: 0.07251908396946566,
  height: 0.864192075416114}
edges:
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
