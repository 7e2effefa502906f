id: syn-3735
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_r+hands_on_hips+reach_side_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_hips
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18012840032009333, volume: 0.11873399195023783,
  height: 0.7862967019593525}
- {id: 1, label: LEG_B, length: 0.21644678012479435, volume: 0.23149164532260033,
  height: 0.4576400841461082}
- {id: 2, label: LOWBODY, length: 0.06465316932935151, volume: 0.12891816075131113,
  height: 0.6746987951807228}
- {id: 3, label: BODY, length: 0.016435595693802905, volume: 0.017197219173069885,
  height: 0.783132530120482}
- {id: 4, label: LOWBODY, length: 0.01655512656646219, volume: 0.01835589706061715,
  height: 0.5662650602409638}
- {id: 5, label: HEAD, length: 0.08281804138095092, volume: 0.11794121234296866, height: 0.9031419796834397}
- {id: 6, label: LEG_A, length: 0.23479169493295676, volume: 0.21246493474814002,
  height: 0.2546512580935989}
- {id: 7, label: ARM_A, length: 0.1881711916515879, volume: 0.15489693865105503, height: 0.7294633077765609}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [6, 7]
