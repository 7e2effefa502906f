id: syn-4331
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:960
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 960
nodes:
- {id: 0, label: LEG_A, length: 0.14499256246683911, volume: 0.0453388289489635, height: 0.027962962962962964}
- {id: 1, label: LEG_A, length: 0.1688579642698157, volume: 0.169232634258698, height: 0.29150702426564495}
- {id: 2, label: UNLABELED, length: 0.03570997723996934, volume: 0.004000484907261485,
  height: 0.09799382716049385}
- {id: 3, label: ARM_A, length: 0.11795669976123588, volume: 0.08546490483694992,
  height: 0.6578947368421053}
- {id: 4, label: LOWBODY, length: 0.10740500775007712, volume: 0.24912110558855616,
  height: 0.6041666666666666}
- {id: 5, label: BODY, length: 0.019508298801385972, volume: 0.013213722875500059,
  height: 0.7430555555555556}
- {id: 6, label: LEG_B, length: 0.1572551622892277, volume: 0.14898775609164747, height: 0.2984457671957672}
- {id: 7, label: ARM_B, length: 0.13769972335417338, volume: 0.09540550369741785,
  height: 0.6369047619047621}
- {id: 8, label: HEAD_BODY_UPARMS, length: 0.11061460406727572, volume: 0.18923505879500543,
  height: 0.8779239766081871}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
