id: syn-4284
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_B, length: 0.1722946863783691, volume: 0.10795603245223763, height: 0.736734693877551}
- {id: 1, label: LEG_A, length: 0.23530982617542145, volume: 0.21093954462182676,
  height: 0.27408637873754144}
- {id: 2, label: BODY, length: 0.023653175708615512, volume: 0.025255168803978018,
  height: 0.794047619047619}
- {id: 3, label: LOWBODY, length: 0.08307903845829476, volume: 0.1920963098665271,
  height: 0.6714285714285715}
- {id: 4, label: HEAD, length: 0.0758577671933536, volume: 0.11842449620518189, height: 0.9135531135531136}
- {id: 5, label: LOWBODY, length: 0.01356818042950039, volume: 0.01308557969118032,
  height: 0.5650793650793651}
- {id: 6, label: LEG_A, length: 0.20466976334481377, volume: 0.17953415336299397,
  height: 0.2648809523809524}
- {id: 7, label: ARM_A, length: 0.12784961903654152, volume: 0.08414027741428945,
  height: 0.704112554112554}
- {id: 8, label: LEG_B, length: 0.06371794327508977, volume: 0.06856843758178487,
  height: 0.518095238095238}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
