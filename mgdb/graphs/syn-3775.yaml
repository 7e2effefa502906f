id: syn-3775
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_B, length: 0.0954642107858305, volume: 0.09621329211746521, height: 0.6429824561403509}
- {id: 1, label: LEG_B, length: 0.26442855137517757, volume: 0.22552807831014937,
  height: 0.28289473684210525}
- {id: 2, label: HEAD_UPARM, length: 0.10099396870332529, volume: 0.14979392065945385,
  height: 0.8942208462332301}
- {id: 3, label: BODY, length: 0.0371511877765598, volume: 0.06646058732612055, height: 0.7441520467836257}
- {id: 4, label: LOWBODY, length: 0.07233966187411124, volume: 0.13871715610510044,
  height: 0.638157894736842}
- {id: 5, label: LEG_A, length: 0.2534970069744251, volume: 0.22952086553323026, height: 0.28289473684210525}
- {id: 6, label: ARM_A, length: 0.17612541251057048, volume: 0.09376609994848015,
  height: 0.6932957393483711}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
