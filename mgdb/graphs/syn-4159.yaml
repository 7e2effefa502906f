id: syn-4159
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 810
nodes:
- {id: 0, label: ARM_A, length: 0.15994609510434987, volume: 0.09660645867542418,
  height: 0.7909698996655519}
- {id: 1, label: LEG_A, length: 0.24455225191714614, volume: 0.24178981937602625,
  height: 0.3213768115942029}
- {id: 2, label: BODY, length: 0.09243748721033493, volume: 0.22400109469074983, height: 0.6820119352088662}
- {id: 3, label: HEAD, length: 0.07143106792561196, volume: 0.11494252873563217, height: 0.9119286510590859}
- {id: 4, label: LEG_B, length: 0.2395138926811898, volume: 0.22673782156540775, height: 0.26949620427881293}
- {id: 5, label: ARM_B, length: 0.1921192051613672, volume: 0.0959222769567597, height: 0.7788686302010285}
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
