id: syn-1569
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2334302037860609, volume: 0.19489836588282186, height: 0.2411542425283408}
- {id: 1, label: ARM_B, length: 0.1935595523089122, volume: 0.15132190779859175, height: 0.6864125932062966}
- {id: 2, label: UNLABELED, length: 0.01025212918351861, volume: 0.006509897701607546,
  height: 0.5023474178403755}
- {id: 3, label: BODY, length: 0.08057737370580305, volume: 0.20619104556928392, height: 0.6267605633802816}
- {id: 4, label: UNLABELED, length: 0.013360834877607227, volume: 0.005845622425933307,
  height: 0.7605633802816902}
- {id: 5, label: HEAD, length: 0.08160776459925796, volume: 0.10933971037597982, height: 0.8873239436619719}
- {id: 6, label: LEG_A, length: 0.2354940811442394, volume: 0.23621628802975955, height: 0.28553137003841234}
- {id: 7, label: ARM_A, length: 0.15171806039460067, volume: 0.08967716221602233,
  height: 0.6730382293762576}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
