id: syn-0146
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19482695875497363, volume: 0.1039421231359811, height: 0.5844054580896686}
- {id: 1, label: LEG_B, length: 0.13513998481309877, volume: 0.06895024361435109,
  height: 0.14518179506737858}
- {id: 2, label: LEG_A, length: 0.09523678983619763, volume: 0.17983168463014912,
  height: 0.39571150097465885}
- {id: 3, label: BODY, length: 0.07997659550098273, volume: 0.20094492839214528, height: 0.5976608187134502}
- {id: 4, label: HEAD, length: 0.08209770987960191, volume: 0.1091097002805256, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.22432462803942474, volume: 0.24258083567104682,
  height: 0.2442289935364727}
- {id: 6, label: ARM_A, length: 0.18839733317572072, volume: 0.09464048427580096,
  height: 0.5964912280701755}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
