id: syn-3800
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1530
nodes:
- {id: 0, label: ARM_A, length: 0.1590543761251658, volume: 0.11246879516489292, height: 0.7402777777777777}
- {id: 1, label: LEG_A, length: 0.2682463041609271, volume: 0.2738142162659309, height: 0.277906976744186}
- {id: 2, label: LOWBODY, length: 0.07059303017027395, volume: 0.13900932860333726,
  height: 0.6848484848484848}
- {id: 3, label: BODY, length: 0.017025083442665356, volume: 0.01313887793982394,
  height: 0.7666666666666666}
- {id: 4, label: HEAD, length: 0.09384972665450467, volume: 0.12258573117855734, height: 0.8877777777777779}
- {id: 5, label: LEG_B, length: 0.24476113095497684, volume: 0.25489423203258443,
  height: 0.3087719298245614}
- {id: 6, label: ARM_B, length: 0.14647034849148632, volume: 0.08408881881487322,
  height: 0.7347826086956522}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
