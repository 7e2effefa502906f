id: syn-3863
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_A, length: 0.1299956977827357, volume: 0.07487391697918014, height: 0.217741935483871}
- {id: 1, label: UNLABELED, length: 0.030572991549479175, volume: 0.003232897969740075,
  height: 0.05913978494623658}
- {id: 2, label: LEG_B, length: 0.038023231450316136, volume: 0.025216604163972586,
  height: 0.025089605734767026}
- {id: 3, label: LEG_B, length: 0.1281203563169291, volume: 0.07694297167981379, height: 0.2172531769305963}
- {id: 4, label: LEG_A, length: 0.034009396979264854, volume: 0.01422475106685633,
  height: 0.023809523809523815}
- {id: 5, label: BODY_LEGS, length: 0.18003653262516361, volume: 0.45480408638303377,
  height: 0.6002304147465436}
- {id: 6, label: BODY, length: 0.020514457657809442, volume: 0.029484029484029485,
  height: 0.7983870967741935}
- {id: 7, label: ARM_A, length: 0.19166820964983616, volume: 0.11043579464632097,
  height: 0.7133194588969822}
- {id: 8, label: ARM_B, length: 0.15457493769691927, volume: 0.0907797749903013, height: 0.7208436724565757}
- {id: 9, label: HEAD, length: 0.09248418829154657, volume: 0.12000517263675158, height: 0.9010752688172045}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [6, 9]
- [8, 9]
