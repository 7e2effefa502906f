id: syn-4106
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.18285158778465588, volume: 0.0992506901538057, height: 0.75662100456621}
- {id: 1, label: BODY, length: 0.013370552394133895, volume: 0.010253713684764033,
  height: 0.8082191780821918}
- {id: 2, label: HEAD, length: 0.08599740951209259, volume: 0.10477192059944787, height: 0.9109589041095889}
- {id: 3, label: BODY_LEGS, length: 0.22642379857020056, volume: 0.5308268699881687,
  height: 0.5547945205479453}
- {id: 4, label: LEG_B, length: 0.16001055563087088, volume: 0.09031155514657552,
  height: 0.14579256360078272}
- {id: 5, label: LEG_A, length: 0.14712773674872406, volume: 0.08702510845274089,
  height: 0.18306351183063507}
- {id: 6, label: ARM_A, length: 0.18421835935932224, volume: 0.07756014197449718,
  height: 0.8986301369863012}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
