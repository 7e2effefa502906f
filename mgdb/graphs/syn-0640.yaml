id: syn-0640
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.21490615863396953, volume: 0.17116917626217892,
  height: 0.6856617647058821}
- {id: 1, label: LEG_B, length: 0.22461565889328083, volume: 0.20980956598759964,
  height: 0.25084459459459457}
- {id: 2, label: BODY, length: 0.07139527511831303, volume: 0.15899025686448184, height: 0.6328124999999999}
- {id: 3, label: HEAD, length: 0.08951749215732221, volume: 0.12189991142604074, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.16634129387713148, volume: 0.1054030115146147, height: 0.8286132812499999}
- {id: 5, label: LEG_A, length: 0.233224121319983, volume: 0.2327280779450841, height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
