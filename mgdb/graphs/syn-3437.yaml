id: syn-3437
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: t_pose
nodes:
- {id: 0, label: UNLABELED, length: 0.02708834105176642, volume: 0.000718132854578097,
  height: 0.8271604938271607}
- {id: 1, label: ARM_B, length: 0.13748600445222417, volume: 0.09652902453620586,
  height: 0.8445698302469136}
- {id: 2, label: LEG_B, length: 0.203060054967399, volume: 0.2461400359066427, height: 0.27416724901001627}
- {id: 3, label: BODY, length: 0.08277944994425256, volume: 0.038659485338120886,
  height: 0.7531565656565655}
- {id: 4, label: LOWBODY, length: 0.05871982858936359, volume: 0.1488330341113106,
  height: 0.6744791666666667}
- {id: 5, label: HEAD, length: 0.12323192052360475, volume: 0.1405146618791143, height: 0.9307546794105933}
- {id: 6, label: LEG_A, length: 0.20274523247707035, volume: 0.2370436864153202, height: 0.27416724901001627}
- {id: 7, label: ARM_A, length: 0.13780082694255277, volume: 0.09096349491322561,
  height: 0.8441840277777779}
- {id: 8, label: UNLABELED, length: 0.02708834105176642, volume: 0.0005984440454817476,
  height: 0.8271604938271606}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
