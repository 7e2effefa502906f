id: syn-4630
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1365
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1365
nodes:
- {id: 0, label: UNLABELED, length: 0.020797015358705796, volume: 0.0014086491055078179,
  height: 0.9606060606060606}
- {id: 1, label: UNLABELED, length: 0.013326187265705511, volume: 0.000633892097478518,
  height: 0.9772727272727273}
- {id: 2, label: ARM_B, length: 0.14626442240947676, volume: 0.08022256655867023,
  height: 0.7964015151515151}
- {id: 3, label: LEG_B, length: 0.15736687223295703, volume: 0.1545288068742076, height: 0.3545173961840627}
- {id: 4, label: BODY, length: 0.04329759479276934, volume: 0.05000704324552754, height: 0.6666666666666665}
- {id: 5, label: BODY_LEGS, length: 0.10003235494400596, volume: 0.27130581772080575,
  height: 0.44494949494949504}
- {id: 6, label: LOWBODY, length: 0.06696896603734222, volume: 0.052894773911818564,
  height: 0.5801346801346801}
- {id: 7, label: UNLABELED, length: 0.012990715593179136, volume: 0.004014649950697281,
  height: 0.6742424242424241}
- {id: 8, label: LOWBODY, length: 0.01771431010206003, volume: 0.022467953232849693,
  height: 0.5959595959595959}
- {id: 9, label: LOWBODY, length: 0.010951679845295046, volume: 0.013241301591773488,
  height: 0.6363636363636364}
- {id: 10, label: HEAD, length: 0.06977631640829593, volume: 0.12635582476405124,
  height: 0.7967914438502673}
- {id: 11, label: ARM_A, length: 0.1556124674937192, volume: 0.12389068882941258,
  height: 0.6437098255280073}
- {id: 12, label: LEG_A, length: 0.13191998596694965, volume: 0.08487110860684602,
  height: 0.19696969696969702}
- {id: 13, label: LOWARM_A, length: 0.03506772819965367, volume: 0.012889139315396533,
  height: 0.435064935064935}
- {id: 14, label: UNLABELED, length: 0.017913383349884543, volume: 0.001267784194957036,
  height: 0.4242424242424242}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 7]
- [2, 10]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 8]
- [4, 9]
- [5, 6]
- [5, 8]
- [5, 12]
- [5, 13]
- [6, 8]
- [7, 9]
- [7, 10]
- [7, 11]
- [8, 9]
- [9, 11]
- [11, 13]
- [11, 14]
- [12, 13]
- [13, 14]
