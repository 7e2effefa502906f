id: syn-3908
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2130
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2130
nodes:
- {id: 0, label: LEG_A, length: 0.24804742496191798, volume: 0.24591962693731997,
  height: 0.23233882030178327}
- {id: 1, label: LEG_B, length: 0.23052182259868595, volume: 0.24729118090796873,
  height: 0.23859556956483655}
- {id: 2, label: BODY, length: 0.0843210840244412, volume: 0.21231655465642574, height: 0.6240997942386831}
- {id: 3, label: ARM_A, length: 0.18714181992971748, volume: 0.08969962968042791,
  height: 0.8529161345253299}
- {id: 4, label: ARM_B, length: 0.1769978048068078, volume: 0.08887669729803868, height: 0.8507875691783736}
- {id: 5, label: HEAD, length: 0.0729700436784295, volume: 0.11589631051981895, height: 0.8382716049382716}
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
