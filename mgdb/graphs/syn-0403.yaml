id: syn-0403
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15056931071485274, volume: 0.09698883500620278,
  height: 0.8742827334376628}
- {id: 1, label: LEG_B, length: 0.24855550469316484, volume: 0.24788541784143453,
  height: 0.2837878333832783}
- {id: 2, label: BODY, length: 0.06779315500081157, volume: 0.1840532310815383, height: 0.691079812206573}
- {id: 3, label: HEAD, length: 0.13395721418315323, volume: 0.13803992331115372, height: 0.9483568075117371}
- {id: 4, label: LEG_A, length: 0.2521014235044165, volume: 0.23717153490470283, height: 0.28348816302067714}
- {id: 5, label: ARM_A, length: 0.14702339190360103, volume: 0.09586105785496786,
  height: 0.8742827334376628}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
