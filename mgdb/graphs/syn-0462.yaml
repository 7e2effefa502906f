id: syn-0462
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.170367621733916, volume: 0.0967849966510382, height: 0.8765508684863523}
- {id: 1, label: BODY, length: 0.07952336227005914, volume: 0.19792364367046217, height: 0.6462365591397848}
- {id: 2, label: HEAD, length: 0.0811458858295437, volume: 0.12971645456575132, height: 0.8940092165898618}
- {id: 3, label: LEG_B, length: 0.23057167230412848, volume: 0.23208305425318157,
  height: 0.28299120234604097}
- {id: 4, label: ARM_A, length: 0.1854955143782163, volume: 0.09723152489394955, height: 0.9261186264308011}
- {id: 5, label: LEG_A, length: 0.2528959434841363, volume: 0.24626032596561737, height: 0.25}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
