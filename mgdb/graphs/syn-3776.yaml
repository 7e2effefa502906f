id: syn-3776
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 810
nodes:
- {id: 0, label: LOWARM_A, length: 0.055471578562761546, volume: 0.04526958290946083,
  height: 0.6552706552706552}
- {id: 1, label: UNLABELED, length: 0.03655125613990554, volume: 0.007502543234994914,
  height: 0.5952380952380951}
- {id: 2, label: LOWBODY, length: 0.038172091228511236, volume: 0.03179043743641913,
  height: 0.5961538461538461}
- {id: 3, label: LEG_B, length: 0.22219100296422598, volume: 0.1865462868769074, height: 0.2948717948717949}
- {id: 4, label: LOWBODY, length: 0.02751589604348919, volume: 0.062436419125127166,
  height: 0.6217948717948718}
- {id: 5, label: LOWBODY, length: 0.03192362947275152, volume: 0.05150050864699898,
  height: 0.6923076923076922}
- {id: 6, label: UNLABELED, length: 0.013867894640690371, volume: 0.005976602238046796,
  height: 0.5769230769230769}
- {id: 7, label: BODY, length: 0.0330724888241954, volume: 0.06408952187182096, height: 0.7642450142450141}
- {id: 8, label: LOWBODY, length: 0.05783367578840655, volume: 0.042344862665310276,
  height: 0.7226107226107223}
- {id: 9, label: HEAD_UPARM, length: 0.08237496951472616, volume: 0.1607324516785351,
  height: 0.9035790598290598}
- {id: 10, label: LEG_A, length: 0.26303843938848614, volume: 0.24071719226856564,
  height: 0.3004807692307693}
- {id: 11, label: ARM_A, length: 0.13798707743185032, volume: 0.10109359104781282,
  height: 0.7206682206682207}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 10]
- [5, 7]
- [5, 8]
- [6, 10]
- [7, 8]
- [7, 9]
- [7, 11]
- [9, 11]
