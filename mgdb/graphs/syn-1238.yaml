id: syn-1238
topology: ARM*2+BODY+HEAD+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r+upper_arm_on_body_l+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD, length: 0.09001740367756601, volume: 0.022284365987940223,
  height: 0.9377777777777777}
- {id: 1, label: ARM_B, length: 0.08821552027180511, volume: 0.07847592414576597,
  height: 0.8457142857142855}
- {id: 2, label: LOWARM_A, length: 0.08687440742676092, volume: 0.04439395263479857,
  height: 0.9766666666666666}
- {id: 3, label: BODY, length: 0.01971279626625851, volume: 0.032421567770689504,
  height: 0.7522222222222222}
- {id: 4, label: HEAD_UPARM, length: 0.08833154839805363, volume: 0.12129686271082757,
  height: 0.8733333333333334}
- {id: 5, label: LEG_B, length: 0.22708981277140022, volume: 0.22948527484051384,
  height: 0.40900900900900905}
- {id: 6, label: LOWBODY, length: 0.07297231835074144, volume: 0.1346674823035917,
  height: 0.6406837606837609}
- {id: 7, label: LEG_A, length: 0.24173049110416528, volume: 0.24215677706895045,
  height: 0.268148148148148}
- {id: 8, label: ARM_A, length: 0.08505570173324878, volume: 0.09481779253692214,
  height: 0.7072592592592594}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 6]
- [3, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
