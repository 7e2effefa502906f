id: syn-1480
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_C, length: 0.3061323088849509, volume: 0.1862183161380716, height: 0.7839864537977744}
- {id: 1, label: LEG_B, length: 0.2476404962283198, volume: 0.24328111068653677, height: 0.26018099547511314}
- {id: 2, label: LOWBODY, length: 0.08568317485724751, volume: 0.05145841294102663,
  height: 0.6780626780626782}
- {id: 3, label: LOWBODY, length: 0.042532575685616275, volume: 0.0915806903579162,
  height: 0.6286799620132953}
- {id: 4, label: BODY, length: 0.038682804231982885, volume: 0.06801681314482232,
  height: 0.737713675213675}
- {id: 5, label: HEAD, length: 0.07490276734949305, volume: 0.12648070309514714, height: 0.9030448717948717}
- {id: 6, label: LEG_A, length: 0.20442587276238952, volume: 0.23296395363647945,
  height: 0.4687304565353346}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
