id: syn-3822
topology: ARM+BODY+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2220
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2220
nodes:
- {id: 0, label: LEG_B, length: 0.2592041582721325, volume: 0.245404293611004, height: 0.34810126582278483}
- {id: 1, label: BODY_ARM, length: 0.09727645458140814, volume: 0.23010669751896132,
  height: 0.6901371308016877}
- {id: 2, label: HEAD_UPARM, length: 0.10201532701820377, volume: 0.17238719629772464,
  height: 0.8982377761231074}
- {id: 3, label: LOWBODY, length: 0.01847070216047218, volume: 0.01529759609204268,
  height: 0.580872011251758}
- {id: 4, label: ARM_A, length: 0.10882901485355011, volume: 0.0913999228692634, height: 0.7414908579465542}
- {id: 5, label: BODY, length: 0.05968196183901848, volume: 0.0520632472040108, height: 0.6044303797468354}
- {id: 6, label: LEG_A, length: 0.29799355173463427, volume: 0.18498521660881861,
  height: 0.27866446523573657}
- {id: 7, label: UNLABELED, length: 0.056528829540580486, volume: 0.008355829798174572,
  height: 0.5954055321143928}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
