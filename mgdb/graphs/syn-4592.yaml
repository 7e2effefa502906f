id: syn-4592
topology: ARM+BODY+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1185
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1185
nodes:
- {id: 0, label: UNLABELED, length: 0.02752951502862294, volume: 0.0009622501850481125,
  height: 0.5333333333333334}
- {id: 1, label: ARM_A, length: 0.12686724735278976, volume: 0.07971872686898594,
  height: 0.6604938271604939}
- {id: 2, label: HEAD_BODY_UPARMS, length: 0.10466669208523863, volume: 0.2085862324204293,
  height: 0.888888888888889}
- {id: 3, label: BODY_UPARM, length: 0.08786548830482696, volume: 0.15721687638786083,
  height: 0.6949588477366256}
- {id: 4, label: LEG_A, length: 0.2598635658121041, volume: 0.23604737231680234, height: 0.2563786008230453}
- {id: 5, label: BODY, length: 0.016977207148830102, volume: 0.0154700222057735, height: 0.5802469135802469}
- {id: 6, label: LEG_B, length: 0.25122721816235527, volume: 0.21968911917098446,
  height: 0.27353121442955963}
- {id: 7, label: LOWARM_A, length: 0.08830200403804198, volume: 0.0777942264988897,
  height: 0.6090534979423868}
- {id: 8, label: UNLABELED, length: 0.01674918723829805, volume: 0.0007401924500370097,
  height: 0.537037037037037}
- {id: 9, label: UNLABELED, length: 0.019951874828892137, volume: 0.0037749814951887487,
  height: 0.537037037037037}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
