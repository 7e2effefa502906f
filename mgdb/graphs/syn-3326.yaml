id: syn-3326
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.11207396233750955, volume: 0.022481365712911757,
  height: 0.9768518518518517}
- {id: 1, label: ARM_B, length: 0.05914658491380568, volume: 0.05842750661216639,
  height: 0.8862701084923308}
- {id: 2, label: HEAD, length: 0.12273732310583269, volume: 0.14450589083914403, height: 0.9276669832225389}
- {id: 3, label: BODY, length: 0.01828265156939232, volume: 0.02662899735513345, height: 0.7983539094650207}
- {id: 4, label: LEG_B, length: 0.22228915826297901, volume: 0.233770137052176, height: 0.30864197530864207}
- {id: 5, label: LOWBODY, length: 0.06926347143275291, volume: 0.18333734070690072,
  height: 0.6790123456790125}
- {id: 6, label: LEG_A, length: 0.23184592258132897, volume: 0.23419091127674924,
  height: 0.2680436847103514}
- {id: 7, label: ARM_A, length: 0.11172075933848791, volume: 0.09172878095696081,
  height: 0.8127572016460906}
- {id: 8, label: UNLABELED, length: 0.021896239822800104, volume: 0.0013224332772301035,
  height: 0.7999999999999999}
- {id: 9, label: UNLABELED, length: 0.03074392663511091, volume: 0.0036066362106275548,
  height: 0.7619047619047619}
edges:
- [0, 1]
- [0, 2]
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
