id: syn-4308
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 330
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.08786483950145811, volume: 0.15302951838425685,
  height: 0.9230769230769231}
- {id: 1, label: ARM_A, length: 0.11500989106896702, volume: 0.06667529777317452,
  height: 0.7371475953565504}
- {id: 2, label: UNLABELED, length: 0.0166853527715849, volume: 0.00958052822371828,
  height: 0.8208955223880595}
- {id: 3, label: ARM_B, length: 0.19993481341085695, volume: 0.1267477990678405, height: 0.7541977611940299}
- {id: 4, label: BODY, length: 0.10818174874566044, volume: 0.29751424132573795, height: 0.6716417910447762}
- {id: 5, label: LEG_B, length: 0.23457975990391228, volume: 0.1720611082340756, height: 0.2548794489092996}
- {id: 6, label: LEG_A, length: 0.23774359459756025, volume: 0.17439150699119627,
  height: 0.2627651217596229}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
