id: syn-3499
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.19009606575779323, volume: 0.1652997995261527, height: 0.7380108669974014}
- {id: 1, label: LEG_B, length: 0.19452759801810984, volume: 0.17769272826681246,
  height: 0.45150602409638546}
- {id: 2, label: LEG_A, length: 0.01936431678916014, volume: 0.021687625296154547,
  height: 0.5763052208835341}
- {id: 3, label: LOWBODY, length: 0.06650120974626302, volume: 0.12070955592005346,
  height: 0.6746987951807228}
- {id: 4, label: BODY, length: 0.016063850177507517, volume: 0.017131401494441405,
  height: 0.783132530120482}
- {id: 5, label: LOWBODY, length: 0.01618067746297728, volume: 0.014276167912034506,
  height: 0.5662650602409638}
- {id: 6, label: HEAD, length: 0.08094483665352256, volume: 0.11755057408419901, height: 0.9031419796834397}
- {id: 7, label: LEG_A, length: 0.2324063694382833, volume: 0.21049753963914708, height: 0.2546512580935989}
- {id: 8, label: ARM_A, length: 0.18391507595638315, volume: 0.1551546078610048, height: 0.7294633077765609}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
- [4, 8]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
