id: syn-1924
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19598017378489294, volume: 0.1665877898722196, height: 0.5941513904476867}
- {id: 1, label: LEG_B, length: 0.22183884759364342, volume: 0.18977756743965926,
  height: 0.20185712778305373}
- {id: 2, label: LOWBODY, length: 0.020643515014951267, volume: 0.030004732607666826,
  height: 0.42798353909465026}
- {id: 3, label: BODY, length: 0.08674494877787153, volume: 0.18163748225272125, height: 0.5381944444444444}
- {id: 4, label: HEAD, length: 0.07959672750748752, volume: 0.11339327969711312, height: 0.7581018518518519}
- {id: 5, label: LEG_A, length: 0.2275504370018144, volume: 0.2238523426407951, height: 0.2328042328042328}
- {id: 6, label: ARM_A, length: 0.16764535031933891, volume: 0.09474680548982489,
  height: 0.8220164609053496}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
