id: syn-4244
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_A, length: 0.18060964496268075, volume: 0.09312997705493319,
  height: 0.7420878601794992}
- {id: 1, label: HEAD, length: 0.07881134363177202, volume: 0.1144553920907005, height: 0.896404109589041}
- {id: 2, label: LEG_A, length: 0.22605557403672139, volume: 0.24348765015521665,
  height: 0.26836861768368614}
- {id: 3, label: LOWBODY, length: 0.06596540742334682, volume: 0.16574436496153327,
  height: 0.6506849315068493}
- {id: 4, label: BODY, length: 0.017345157779893865, volume: 0.013902011067620464,
  height: 0.7579908675799087}
- {id: 5, label: ARM_B, length: 0.20171852294103867, volume: 0.13254150357673103,
  height: 0.7827245053272448}
- {id: 6, label: LEG_B, length: 0.22949434922454637, volume: 0.236739101093265, height: 0.2779299847792997}
edges:
- [0, 1]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
