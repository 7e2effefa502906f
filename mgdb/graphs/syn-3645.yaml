id: syn-3645
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+t_pose+lunge_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: t_pose
  left_arm_pose: lunge_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1807645938680661, volume: 0.1174140104448046, height: 0.8484464172479391}
- {id: 1, label: LEG_B, length: 0.23006166654492044, volume: 0.24749384716969805,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.06974098653863757, volume: 0.17131880665105947, height: 0.6693440428380188}
- {id: 3, label: HEAD, length: 0.0793846617940952, volume: 0.12125577765772255, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.2297049809978666, volume: 0.23782940152470133, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.1754369705343829, volume: 0.10336754907257338, height: 0.8749282845668389}
- {id: 6, label: UNLABELED, length: 0.01748194080222549, volume: 0.0007203313524221141,
  height: 0.923694779116466}
- {id: 7, label: UNLABELED, length: 0.017424198919805657, volume: 0.0006002761270184285,
  height: 0.8965863453815262}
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
- [5, 6]
- [5, 7]
- [6, 7]
