id: syn-2345
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.014922210590091052, volume: 0.0005308258133009782,
  height: 0.7780898876404493}
- {id: 1, label: UNLABELED, length: 0.018580158449596654, volume: 0.0018199742170319252,
  height: 0.7790262172284643}
- {id: 2, label: ARM_B, length: 0.14700173141128595, volume: 0.10540684006976567,
  height: 0.7419743178170144}
- {id: 3, label: UNLABELED, length: 0.01365137196791391, volume: 0.0003791612952149845,
  height: 0.7865168539325842}
- {id: 4, label: UNLABELED, length: 0.0215206868543959, volume: 0.0010616516266019563,
  height: 0.7818352059925093}
- {id: 5, label: LEG_B, length: 0.23052900673348248, volume: 0.2417532418290741, height: 0.22830504422663153}
- {id: 6, label: BODY, length: 0.06901288939074954, volume: 0.1829074088117085, height: 0.5678838951310861}
- {id: 7, label: UNLABELED, length: 0.014188655182524575, volume: 0.006749071054826723,
  height: 0.6729088639200997}
- {id: 8, label: LEG_A, length: 0.2284709587260231, volume: 0.23864411920831122, height: 0.24157303370786515}
- {id: 9, label: HEAD, length: 0.07245472622113165, volume: 0.12155911124592401, height: 0.7696629213483145}
- {id: 10, label: ARM_A, length: 0.16966760447280535, volume: 0.09918859482823993,
  height: 0.8476123595505618}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 6]
- [2, 7]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
- [7, 9]
- [7, 10]
- [9, 10]
