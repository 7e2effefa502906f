id: syn-3773
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.13533072850118918, volume: 0.10005321979776478,
  height: 0.7425352112676057}
- {id: 1, label: LEG_B, length: 0.244603405444325, volume: 0.26263970196913256, height: 0.29607431824992503}
- {id: 2, label: HEAD, length: 0.0765592548294721, volume: 0.11814795103778605, height: 0.9014084507042254}
- {id: 3, label: UNLABELED, length: 0.013348047680753332, volume: 0.00532197977647685,
  height: 0.7887323943661971}
- {id: 4, label: BODY, length: 0.05048368703794101, volume: 0.10883448642895158, height: 0.7112676056338029}
- {id: 5, label: LOWBODY, length: 0.04293822310245804, volume: 0.036056412985630656,
  height: 0.5985915492957746}
- {id: 6, label: LOWBODY, length: 0.01934785819943272, volume: 0.024215007982969668,
  height: 0.6267605633802816}
- {id: 7, label: LEG_A, length: 0.26198230943038775, volume: 0.2498669505055881, height: 0.2728528030930682}
- {id: 8, label: ARM_A, length: 0.15540648577404084, volume: 0.09486428951569983,
  height: 0.7595920349684313}
edges:
- [0, 3]
- [0, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 8]
- [3, 4]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [6, 7]
