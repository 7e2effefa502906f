id: syn-3519
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10230016620696353, volume: 0.10209573980760421,
  height: 0.6334635416666666}
- {id: 1, label: LOWBODY, length: 0.06927922176137173, volume: 0.1047869903802107,
  height: 0.578926282051282}
- {id: 2, label: LEG_B, length: 0.24653527033729497, volume: 0.26259734310581767,
  height: 0.2473323170731707}
- {id: 3, label: BODY, length: 0.030633891636430308, volume: 0.039567109482363715,
  height: 0.7177083333333332}
- {id: 4, label: LEG_A, length: 0.2602139364681788, volume: 0.2624255611543747, height: 0.24888392857142852}
- {id: 5, label: HEAD_UPARM, length: 0.09132685429833931, volume: 0.14429683921209344,
  height: 0.8749999999999999}
- {id: 6, label: ARM_A, length: 0.19971065929142134, volume: 0.0842304168575355, height: 0.8017857142857144}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
