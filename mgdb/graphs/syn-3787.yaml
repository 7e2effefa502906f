id: syn-3787
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1110
nodes:
- {id: 0, label: UNLABELED, length: 0.029677537569720913, volume: 0.0012442453651860148,
  height: 0.5341772151898735}
- {id: 1, label: LOWARM_A, length: 0.10444528525201423, volume: 0.05536891875077766,
  height: 0.6396128071481757}
- {id: 2, label: LEG_A, length: 0.19652878918973316, volume: 0.11683463979096678,
  height: 0.20496100242935686}
- {id: 3, label: BODY_LEGS, length: 0.13004227270901353, volume: 0.31454522831902454,
  height: 0.5565951201614382}
- {id: 4, label: ARM_A, length: 0.05118618071890733, volume: 0.06071917382107752,
  height: 0.745253164556962}
- {id: 5, label: HEAD_UPARM, length: 0.10171697562272382, volume: 0.18091327609804655,
  height: 0.8984859766691486}
- {id: 6, label: LEG_B, length: 0.21089138465736834, volume: 0.11708348886400398,
  height: 0.18246094195461277}
- {id: 7, label: ARM_B, length: 0.12475674618039136, volume: 0.11148438472066692,
  height: 0.7004219409282701}
- {id: 8, label: BODY, length: 0.02303085150205515, volume: 0.013064576334453156,
  height: 0.7679324894514767}
- {id: 9, label: LOWBODY, length: 0.027723976598072103, volume: 0.02874206793579694,
  height: 0.7215189873417721}
edges:
- [0, 1]
- [1, 3]
- [1, 9]
- [2, 3]
- [2, 6]
- [3, 6]
- [3, 9]
- [4, 8]
- [4, 9]
- [5, 7]
- [5, 8]
- [7, 8]
- [8, 9]
