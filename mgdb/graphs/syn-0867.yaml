id: syn-0867
topology: ARM*2+BODY+HEAD+LEG*2/c3
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.022948351099318077, volume: 0.000810226863521786,
  height: 0.7071078431372548}
- {id: 1, label: UNLABELED, length: 0.015589069965215826, volume: 0.0027007562117392866,
  height: 0.7361111111111112}
- {id: 2, label: ARM_B, length: 0.1160174174832831, volume: 0.07778177889809146, height: 0.8427502579979361}
- {id: 3, label: UNLABELED, length: 0.036226241756151634, volume: 0.0013503781058696433,
  height: 0.7529411764705883}
- {id: 4, label: UNLABELED, length: 0.032316542984750556, volume: 0.0017104789341015484,
  height: 0.732843137254902}
- {id: 5, label: BODY, length: 0.02110010160095681, volume: 0.022326251350378107,
  height: 0.8174019607843137}
- {id: 6, label: HEAD, length: 0.11121653233391239, volume: 0.15133237306445801, height: 0.9352425180598557}
- {id: 7, label: LEG_B, length: 0.21106531901951234, volume: 0.21272956427799783,
  height: 0.2942372070779532}
- {id: 8, label: ARM_A, length: 0.1561627775567991, volume: 0.09848757652142598, height: 0.8093681917211331}
- {id: 9, label: LOWBODY, length: 0.07727156434994874, volume: 0.1998559596687072,
  height: 0.6978291316526611}
- {id: 10, label: LEG_A, length: 0.20008608185015134, volume: 0.230914656103709, height: 0.3163054695562436}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [4, 8]
- [5, 6]
- [5, 8]
- [5, 9]
- [7, 9]
- [7, 10]
- [8, 9]
- [9, 10]
