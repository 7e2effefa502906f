id: syn-4690
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 285
nodes:
- {id: 0, label: LOWARM_A, length: 0.07393051456478512, volume: 0.046923577470898696,
  height: 0.7025316455696203}
- {id: 1, label: ARM_A, length: 0.047840459785965225, volume: 0.04569445448629889,
  height: 0.7566807313642757}
- {id: 2, label: LEG_A, length: 0.1646981043039976, volume: 0.09117200491649194, height: 0.18512658227848103}
- {id: 3, label: LEG_B, length: 0.04469816279795338, volume: 0.014749475815197742,
  height: 0.33544303797468356}
- {id: 4, label: LEG_A, length: 0.029822696048400484, volume: 0.030944978671101145,
  height: 0.41139240506329106}
- {id: 5, label: UNLABELED, length: 0.017379474477364376, volume: 0.008242354132022268,
  height: 0.7932489451476792}
- {id: 6, label: HEAD_UPARM, length: 0.08408104448683056, volume: 0.14272286891764877,
  height: 0.9042721518987341}
- {id: 7, label: BODY, length: 0.07032683572493803, volume: 0.12283999710794591, height: 0.7098344693281402}
- {id: 8, label: BODY_LEGS, length: 0.08110895707342458, volume: 0.19521365049526426,
  height: 0.5379746835443038}
- {id: 9, label: LOWBODY, length: 0.046369989012308745, volume: 0.04106716795604078,
  height: 0.5933544303797468}
- {id: 10, label: LEG_B, length: 0.1925317478464676, volume: 0.14236136215747233,
  height: 0.2105263157894737}
- {id: 11, label: ARM_B, length: 0.14721201387756414, volume: 0.11806810787361724,
  height: 0.6962025316455697}
edges:
- [0, 1]
- [0, 5]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 8]
- [4, 10]
- [5, 6]
- [5, 7]
- [5, 11]
- [6, 7]
- [6, 11]
- [7, 8]
- [7, 9]
- [7, 11]
- [8, 9]
- [8, 10]
