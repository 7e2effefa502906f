id: syn-2296
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18273857748176736, volume: 0.13618237905349484,
  height: 0.9144610663598005}
- {id: 1, label: LEG_B, length: 0.24128678290783406, volume: 0.24151681589045218,
  height: 0.39853325296363273}
- {id: 2, label: BODY, length: 0.07375574555779602, volume: 0.1659769769016628, height: 0.6585091420534459}
- {id: 3, label: HEAD, length: 0.08877031610937228, volume: 0.09096381009705816, height: 0.8790436005625878}
- {id: 4, label: ARM_A, length: 0.18273857748176736, volume: 0.12948611842600255,
  height: 0.9144610663598005}
- {id: 5, label: LEG_A, length: 0.23071000046146292, volume: 0.2358738996313295, height: 0.2667205314660202}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
