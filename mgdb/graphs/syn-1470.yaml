id: syn-1470
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028529242875708773, volume: 0.0010562450488513335,
  height: 0.5666666666666665}
- {id: 1, label: ARM_B, length: 0.1779127724788166, volume: 0.09677845260100343, height: 0.7338638373121134}
- {id: 2, label: LEG_B, length: 0.2398306004153657, volume: 0.2470293108001056, height: 0.3983739837398374}
- {id: 3, label: BODY, length: 0.019235403063001755, volume: 0.01993662529706892,
  height: 0.7756410256410255}
- {id: 4, label: HEAD_UPARM, length: 0.08756503202055142, volume: 0.14048059149722736,
  height: 0.8974358974358974}
- {id: 5, label: LEG_A, length: 0.2602841439941888, volume: 0.24320042249801951, height: 0.25384615384615383}
- {id: 6, label: LOWBODY, length: 0.07927525796011858, volume: 0.16094533931872193,
  height: 0.6602564102564102}
- {id: 7, label: ARM_A, length: 0.10736754719224834, volume: 0.09057301293900184,
  height: 0.7070512820512822}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
