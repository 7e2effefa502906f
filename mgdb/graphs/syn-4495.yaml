id: syn-4495
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3435
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3435
nodes:
- {id: 0, label: LOWARM_A, length: 0.09322504774431366, volume: 0.09332999415644046,
  height: 0.563849765258216}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.23170919575540466, volume: 0.419984973703982,
  height: 0.8024931196373642}
- {id: 2, label: LEG_B, length: 0.33169427260622597, volume: 0.18899741213790805,
  height: 0.24960876369327067}
- {id: 3, label: BODY, length: 0.0326224246158835, volume: 0.038317054845980476, height: 0.5692488262910798}
- {id: 4, label: LEG_A, length: 0.31074905927817226, volume: 0.2593705651556892, height: 0.3031522468142186}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
