id: syn-2918
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.18266204178114454, volume: 0.10217113665389527,
  height: 0.8179012345679013}
- {id: 1, label: LEG_B, length: 0.24697269550622716, volume: 0.2594721157939549, height: 0.2816555872111427}
- {id: 2, label: BODY, length: 0.062132558354828595, volume: 0.16847594721157938,
  height: 0.6916323731138547}
- {id: 3, label: HEAD, length: 0.07567074303318036, volume: 0.11579395487441464, height: 0.9005083514887436}
- {id: 4, label: LOWBODY, length: 0.01645961221371765, volume: 0.020647083865474668,
  height: 0.5802469135802469}
- {id: 5, label: ARM_A, length: 0.19272458114702268, volume: 0.13484461472967219,
  height: 0.7454275262917238}
- {id: 6, label: LEG_A, length: 0.22337776796387898, volume: 0.19859514687100893,
  height: 0.2779567006620147}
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
- [4, 5]
- [4, 6]
- [5, 6]
