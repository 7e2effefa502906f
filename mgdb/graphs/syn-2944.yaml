id: syn-2944
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.023035090493223824, volume: 0.0027480916030534356,
  height: 0.7407407407407408}
- {id: 1, label: UNLABELED, length: 0.01785807204283062, volume: 0.0009923664122137405,
  height: 0.7469135802469136}
- {id: 2, label: ARM_B, length: 0.16294724098677324, volume: 0.113587786259542, height: 0.8233024691358024}
- {id: 3, label: HEAD, length: 0.0723766647085887, volume: 0.12007633587786261, height: 0.9066358024691359}
- {id: 4, label: BODY, length: 0.08188891973248244, volume: 0.18229007633587788, height: 0.6977880658436214}
- {id: 5, label: ARM_A, length: 0.15442581656402912, volume: 0.09198473282442748,
  height: 0.8159371492704827}
- {id: 6, label: LEG_B, length: 0.22154008144883502, volume: 0.2437404580152672, height: 0.3025514403292181}
- {id: 7, label: LEG_A, length: 0.23021196993757578, volume: 0.24251908396946567,
  height: 0.28524166868393447}
- {id: 8, label: UNLABELED, length: 0.03571614408566126, volume: 0.002061068702290077,
  height: 0.7601410934744269}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 8]
- [6, 7]
