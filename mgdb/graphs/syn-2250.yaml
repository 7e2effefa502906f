id: syn-2250
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.013434587683332624, volume: 0.0005307855626326965,
  height: 0.9111842105263156}
- {id: 1, label: UNLABELED, length: 0.016727867922402554, volume: 0.0018198362147406736,
  height: 0.9122807017543858}
- {id: 2, label: ARM_B, length: 0.1327129295684799, volume: 0.093190779496512, height: 0.8690476190476192}
- {id: 3, label: UNLABELED, length: 0.012290441325262746, volume: 0.0003791325447376404,
  height: 0.9210526315789473}
- {id: 4, label: UNLABELED, length: 0.019375249585534854, volume: 0.001061571125265393,
  height: 0.9155701754385964}
- {id: 5, label: LEG_B, length: 0.2086764253639198, volume: 0.23976342129208372, height: 0.28289473684210525}
- {id: 6, label: BODY, length: 0.05721113355956684, volume: 0.03738246891113134, height: 0.7697368421052629}
- {id: 7, label: LOWBODY, length: 0.06321397877661672, volume: 0.16446769790718838,
  height: 0.665296052631579}
- {id: 8, label: HEAD, length: 0.07163394159526297, volume: 0.12572035183500152, height: 0.8939628482972135}
- {id: 9, label: LEG_A, length: 0.21018236853460823, volume: 0.2401425538368214, height: 0.2673572228443448}
- {id: 10, label: ARM_A, length: 0.1327129295684799, volume: 0.09175007582650896,
  height: 0.8690476190476193}
- {id: 11, label: UNLABELED, length: 0.019375249585534857, volume: 0.001061571125265393,
  height: 0.9155701754385964}
- {id: 12, label: UNLABELED, length: 0.012290441325262757, volume: 0.0003791325447376404,
  height: 0.9210526315789473}
- {id: 13, label: UNLABELED, length: 0.013434587683332624, volume: 0.0005307855626326965,
  height: 0.9111842105263156}
- {id: 14, label: UNLABELED, length: 0.01672786792240256, volume: 0.0018198362147406736,
  height: 0.912280701754386}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [2, 8]
- [2, 10]
- [5, 7]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 10]
- [7, 8]
- [7, 9]
- [7, 10]
- [8, 10]
- [10, 11]
- [10, 14]
- [11, 14]
- [12, 13]
- [12, 14]
- [13, 14]
