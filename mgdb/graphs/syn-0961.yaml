id: syn-0961
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: UNLABELED, length: 0.02036887935885314, volume: 0.0011615439599714083,
  height: 0.4885057471264368}
- {id: 1, label: UNLABELED, length: 0.01993842500587294, volume: 0.0009828448892065763,
  height: 0.4885057471264368}
- {id: 2, label: ARM_B, length: 0.16193033018322087, volume: 0.10954253037884205,
  height: 0.6320420036895132}
- {id: 3, label: LOWBODY, length: 0.07447423873237287, volume: 0.16592208720514656,
  height: 0.5752234993614305}
- {id: 4, label: LEG_B, length: 0.2523919003069289, volume: 0.27626876340243034, height: 0.24211298606016135}
- {id: 5, label: BODY, length: 0.018085441358052175, volume: 0.014921372408863475,
  height: 0.6781609195402298}
- {id: 6, label: HEAD, length: 0.07920673322687809, volume: 0.12124731951393854, height: 0.7753147235905855}
- {id: 7, label: LEG_A, length: 0.20479421827130945, volume: 0.2208720514653324, height: 0.383847549909256}
- {id: 8, label: ARM_A, length: 0.16880983355651155, volume: 0.08908148677626879,
  height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
