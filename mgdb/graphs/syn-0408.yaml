id: syn-0408
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.15817823817803278, volume: 0.09638690678446031,
  height: 0.8512323943661972}
- {id: 1, label: LEG_B, length: 0.20677704693633842, volume: 0.2474798957979386, height: 0.4665492957746479}
- {id: 2, label: HEAD, length: 0.1255484806559972, volume: 0.1290066825235021, height: 0.9398699891657637}
- {id: 3, label: BODY, length: 0.04017585692268705, volume: 0.0345452486125269, height: 0.7605633802816902}
- {id: 4, label: LOWBODY, length: 0.05813955471667142, volume: 0.1292332087439121,
  height: 0.6901408450704225}
- {id: 5, label: UNLABELED, length: 0.015186434949162445, volume: 0.00419073507758523,
  height: 0.7934272300469484}
- {id: 6, label: LEG_A, length: 0.2391384624397244, volume: 0.26277041567561443, height: 0.27758215962441324}
- {id: 7, label: ARM_A, length: 0.15685592520138636, volume: 0.09638690678446031,
  height: 0.8490316901408451}
edges:
- [0, 2]
- [0, 5]
- [0, 7]
- [1, 4]
- [1, 6]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 7]
