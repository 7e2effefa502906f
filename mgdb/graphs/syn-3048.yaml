id: syn-3048
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02181312279691621, volume: 0.0005757881099755289,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.017740792638919298, volume: 0.0018713113574204692,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.016224525130120123, volume: 0.0010076291924571755,
  height: 0.9386574074074073}
- {id: 3, label: ARM_B, length: 0.16778405742858396, volume: 0.0957247732834317, height: 0.7640291806958474}
- {id: 4, label: LEG_B, length: 0.22179137918126587, volume: 0.2643587159925147, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.05961944191914209, volume: 0.15539081617964587, height: 0.5287037037037037}
- {id: 6, label: HEAD, length: 0.08499664926632006, volume: 0.11494170145386497, height: 0.7770467836257309}
- {id: 7, label: LEG_A, length: 0.230189811384105, volume: 0.26543831869871887, height: 0.22032828282828276}
- {id: 8, label: ARM_A, length: 0.17984022025462723, volume: 0.10069094573197063,
  height: 0.587826797385621}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
- [5, 8]
- [6, 8]
