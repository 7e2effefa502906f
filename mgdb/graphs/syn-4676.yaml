id: syn-4676
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 285
nodes:
- {id: 0, label: BODY, length: 0.06297859341735071, volume: 0.08999783659046658, height: 0.7109250398724084}
- {id: 1, label: HEAD_UPARM, length: 0.09377176979133314, volume: 0.18078892334318888,
  height: 0.8942208462332301}
- {id: 2, label: ARM_A, length: 0.1398887246813362, volume: 0.09259392803057619, height: 0.6178947368421054}
- {id: 3, label: LEG_A, length: 0.24826005304871793, volume: 0.23480204802769164,
  height: 0.271834477498093}
- {id: 4, label: ARM_B, length: 0.1684170020279, volume: 0.10946852239128867, height: 0.5988408521303257}
- {id: 5, label: LOWBODY, length: 0.031171098049813915, volume: 0.05603230691569914,
  height: 0.6103801169590642}
- {id: 6, label: LEG_B, length: 0.2555127589835481, volume: 0.2363164347010889, height: 0.26577081000373265}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [5, 6]
