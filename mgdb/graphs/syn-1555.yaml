id: syn-1555
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.19277973337590398, volume: 0.0989010989010989, height: 0.7796825396825396}
- {id: 1, label: LEG_B, length: 0.20927028539096934, volume: 0.2475919142585809, height: 0.40623306233062334}
- {id: 2, label: BODY, length: 0.0773459622112665, volume: 0.1832858499525166, height: 0.5895424836601307}
- {id: 3, label: LEG_A, length: 0.2574172430390939, volume: 0.25830959164292494, height: 0.22549019607843138}
- {id: 4, label: HEAD, length: 0.08211707443569716, volume: 0.11043277709944377, height: 0.7826388888888889}
- {id: 5, label: ARM_A, length: 0.18106970154706917, volume: 0.1014787681454348, height: 0.8295138888888889}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
