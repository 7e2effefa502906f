id: syn-3498
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19480163144223192, volume: 0.17339003645200488,
  height: 0.7320711417096961}
- {id: 1, label: LEG_A, length: 0.23568800460765657, volume: 0.2186512758201701, height: 0.26048192771084333}
- {id: 2, label: LOWBODY, length: 0.01931424649165529, volume: 0.010692588092345079,
  height: 0.5672690763052209}
- {id: 3, label: LOWBODY, length: 0.0660500065342077, volume: 0.12138517618469015,
  height: 0.6746987951807228}
- {id: 4, label: BODY, length: 0.01595485876478402, volume: 0.017132442284325637,
  height: 0.783132530120482}
- {id: 5, label: HEAD, length: 0.08039563506099943, volume: 0.11755771567436209, height: 0.9031419796834397}
- {id: 6, label: LEG_A, length: 0.01923293208250799, volume: 0.021142162818955042,
  height: 0.5763052208835341}
- {id: 7, label: LEG_B, length: 0.19359025598187687, volume: 0.17746051032806803,
  height: 0.45150602409638546}
- {id: 8, label: ARM_A, length: 0.17497242903408014, volume: 0.142588092345079, height: 0.7358182730923695}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 8]
