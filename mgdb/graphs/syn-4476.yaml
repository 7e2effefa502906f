id: syn-4476
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_A, length: 0.1589704587351182, volume: 0.1265931794695143, height: 0.6779411764705883}
- {id: 1, label: HEAD_UPARM, length: 0.13242698815330595, volume: 0.23337926283155358,
  height: 0.8823529411764707}
- {id: 2, label: BODY_ARM, length: 0.09950224943391978, volume: 0.1543231140199793,
  height: 0.6764705882352942}
- {id: 3, label: LEG_A, length: 0.3093003376941326, volume: 0.23527385463313813, height: 0.26797385620915026}
- {id: 4, label: LEG_B, length: 0.2997999659835235, volume: 0.25043058904581467, height: 0.288515406162465}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
