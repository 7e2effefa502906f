id: syn-3790
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_A, length: 0.12414084507227062, volume: 0.10366492146596859,
  height: 0.7398205659075222}
- {id: 1, label: LEG_A, length: 0.28358546173783256, volume: 0.2595549738219895, height: 0.278445883441258}
- {id: 2, label: BODY, length: 0.06426593850084324, volume: 0.14973821989528796, height: 0.6811594202898552}
- {id: 3, label: UNLABELED, length: 0.018840907694623914, volume: 0.009685863874345549,
  height: 0.7713365539452497}
- {id: 4, label: HEAD, length: 0.10488777804326062, volume: 0.13481675392670156, height: 0.8982286634460545}
- {id: 5, label: LEG_B, length: 0.27271651612078296, volume: 0.2400523560209424, height: 0.2917874396135265}
- {id: 6, label: ARM_B, length: 0.13156255283038606, volume: 0.1024869109947644, height: 0.7138779095300837}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
