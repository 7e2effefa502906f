id: syn-1417
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.24906052556369798, volume: 0.26067052645751987,
  height: 0.2415966386554622}
- {id: 1, label: ARM_B, length: 0.18893302752730576, volume: 0.09990574929311971,
  height: 0.8325066137566137}
- {id: 2, label: BODY, length: 0.07370431749074594, volume: 0.18244243974686955, height: 0.6313025210084033}
- {id: 3, label: LEG_A, length: 0.20559809919810637, volume: 0.24033930254476912,
  height: 0.43524970963995363}
- {id: 4, label: HEAD, length: 0.0813002055394503, volume: 0.11135047798572777, height: 0.832983193277311}
- {id: 5, label: ARM_A, length: 0.17457215547204605, volume: 0.10448364077016292,
  height: 0.6808292282430213}
- {id: 6, label: UNLABELED, length: 0.02683166920864757, volume: 0.0008078632018311566,
  height: 0.5261904761904761}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [5, 6]
