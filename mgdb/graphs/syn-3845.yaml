id: syn-3845
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_A, length: 0.16968381652663794, volume: 0.0865447849533079, height: 0.6830632716049382}
- {id: 1, label: HEAD, length: 0.10640068313648537, volume: 0.14415362356964356, height: 0.9123456790123459}
- {id: 2, label: BODY_ARM, length: 0.12068739055315922, volume: 0.2847560173615678,
  height: 0.6877572016460904}
- {id: 3, label: LEG_A, length: 0.2988193937110747, volume: 0.24648165197948177, height: 0.27810077519379833}
- {id: 4, label: LEG_B, length: 0.30440871607264286, volume: 0.23806392213599895,
  height: 0.26666666666666655}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
