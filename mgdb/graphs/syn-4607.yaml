id: syn-4607
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1545
nodes:
- {id: 0, label: LEG_B, length: 0.30535173014557876, volume: 0.2399668074834038, height: 0.2475}
- {id: 1, label: BODY_ARM, length: 0.06922708437372323, volume: 0.11036511768255886,
  height: 0.6125}
- {id: 2, label: LEG_A, length: 0.2987372241180439, volume: 0.23317742908871458, height: 0.26956521739130435}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.16702327614552148, volume: 0.31027459263729634,
  height: 0.8375}
- {id: 4, label: ARM_A, length: 0.15966068521713248, volume: 0.10621605310802656,
  height: 0.5869791666666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
