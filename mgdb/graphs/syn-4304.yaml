id: syn-4304
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_A, length: 0.2723912011659681, volume: 0.24396782841823056, height: 0.2955676164631387}
- {id: 1, label: LOWBODY, length: 0.052373381045262825, volume: 0.09892761394101877,
  height: 0.6778606965174129}
- {id: 2, label: ARM_A, length: 0.13641884573783614, volume: 0.0920911528150134, height: 0.7354138398914519}
- {id: 3, label: LEG_B, length: 0.27370326923540883, volume: 0.24946380697050938,
  height: 0.29251469923111706}
- {id: 4, label: HEAD_UPARM, length: 0.08961813704390735, volume: 0.17439678284182306,
  height: 0.9029850746268656}
- {id: 5, label: BODY, length: 0.0383927987236257, volume: 0.06166219839142091, height: 0.7686567164179104}
- {id: 6, label: ARM_B, length: 0.13710236704799114, volume: 0.07949061662198391,
  height: 0.6599610642439974}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
