id: syn-3502
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
nodes:
- {id: 0, label: LOWBODY, length: 0.04630959582367113, volume: 0.03895948929061512,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.15638790786258622, volume: 0.13173438339001253,
  height: 0.6899047619047619}
- {id: 2, label: BODY, length: 0.018347632019217477, volume: 0.012409760754131617,
  height: 0.7533333333333333}
- {id: 3, label: LEG_B, length: 0.20499723912092266, volume: 0.20732653182984312,
  height: 0.2506060606060606}
- {id: 4, label: LOWBODY, length: 0.014607120746241502, volume: 0.011216514527772807,
  height: 0.515}
- {id: 5, label: LOWBODY, length: 0.05886282558054547, volume: 0.09754787900483265,
  height: 0.6271111111111112}
- {id: 6, label: HEAD, length: 0.08168995196926766, volume: 0.12451524372054174, height: 0.8726666666666665}
- {id: 7, label: LOWBODY, length: 0.018347632019217484, volume: 0.012409760754131617,
  height: 0.7533333333333333}
- {id: 8, label: LEG_A, length: 0.19685503221848938, volume: 0.1968856273492035, height: 0.2665217391304349}
- {id: 9, label: ARM_A, length: 0.15728546681616987, volume: 0.13000417636179226,
  height: 0.6923809523809524}
- {id: 10, label: LOWBODY, length: 0.04630959582367115, volume: 0.03699063301712309,
  height: 0.7253333333333333}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [4, 5]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 7]
- [5, 8]
- [5, 9]
- [6, 7]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
