id: syn-4265
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 360
nodes:
- {id: 0, label: HEAD_UPARMS_BODY, length: 0.10117753018579854, volume: 0.18686868686868685,
  height: 0.8951099537037038}
- {id: 1, label: ARM_B, length: 0.16017824480872211, volume: 0.0966070966070966, height: 0.6459297839506174}
- {id: 2, label: LEG_B, length: 0.26332701767965766, volume: 0.21445221445221443,
  height: 0.27678571428571425}
- {id: 3, label: BODY, length: 0.09248118330867583, volume: 0.1667961667961668, height: 0.6607349537037037}
- {id: 4, label: LEG_A, length: 0.25830837441261495, volume: 0.2165242165242165, height: 0.25883838383838376}
- {id: 5, label: ARM_A, length: 0.12452764960453087, volume: 0.11875161875161874,
  height: 0.6784844054580895}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
