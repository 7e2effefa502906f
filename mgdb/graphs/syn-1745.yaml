id: syn-1745
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1635686692424117, volume: 0.11142507299613828, height: 0.631764705882353}
- {id: 1, label: HEAD, length: 0.08127511491925116, volume: 0.11651125553357823, height: 0.8058823529411764}
- {id: 2, label: LOWBODY, length: 0.07533921507259518, volume: 0.18103042290665913,
  height: 0.6}
- {id: 3, label: BODY, length: 0.014330529914685152, volume: 0.015823679005368747,
  height: 0.7}
- {id: 4, label: ARM_A, length: 0.17740271960501408, volume: 0.08834887444664218,
  height: 0.8742393509127789}
- {id: 5, label: LEG_B, length: 0.25539579079010694, volume: 0.2464914759348215, height: 0.2588235294117647}
- {id: 6, label: LEG_A, length: 0.23268796045593582, volume: 0.24036921917679194,
  height: 0.2714090287277703}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
