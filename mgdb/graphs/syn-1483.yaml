id: syn-1483
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_C, length: 0.3041437000321795, volume: 0.19822713257965058, height: 0.7636932707355241}
- {id: 1, label: LEG_B, length: 0.23034926349128287, volume: 0.21826824254881808,
  height: 0.24759669125866307}
- {id: 2, label: LOWBODY, length: 0.04995287131444184, volume: 0.040339157245632064,
  height: 0.6363636363636365}
- {id: 3, label: BODY, length: 0.029202798516419496, volume: 0.022610483042137718,
  height: 0.8470824949698191}
- {id: 4, label: LOWBODY, length: 0.03563701296721524, volume: 0.06551901336073998,
  height: 0.6989436619718311}
- {id: 5, label: HEAD, length: 0.04129899372116931, volume: 0.07887975334018499, height: 0.9366197183098591}
- {id: 6, label: LOWBODY, length: 0.04758011511299905, volume: 0.10701438848920865,
  height: 0.583568075117371}
- {id: 7, label: LOWBODY, length: 0.036217996443025945, volume: 0.03404419321685509,
  height: 0.8221830985915494}
- {id: 8, label: LEG_A, length: 0.2256172484012668, volume: 0.23509763617677287, height: 0.2856380708493385}
edges:
- [0, 4]
- [0, 7]
- [1, 6]
- [1, 8]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [6, 8]
