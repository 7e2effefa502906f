id: syn-4021
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_B, length: 0.16375805149090447, volume: 0.08855694851960523,
  height: 0.888888888888889}
- {id: 1, label: HEAD, length: 0.08431709407443173, volume: 0.11576420378767671, height: 0.9017857142857144}
- {id: 2, label: BODY, length: 0.018489542720164863, volume: 0.016137636703120833,
  height: 0.8024691358024693}
- {id: 3, label: LOWBODY, length: 0.08382871783487209, volume: 0.1853827687383302,
  height: 0.6940883190883191}
- {id: 4, label: LEG_B, length: 0.2661397213897664, volume: 0.25073352894105094, height: 0.2741126543209877}
- {id: 5, label: ARM_A, length: 0.1702854127674031, volume: 0.0937583355561483, height: 0.6980820105820106}
- {id: 6, label: LEG_A, length: 0.21318145972245728, volume: 0.24966657775406775,
  height: 0.38126361655773416}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
