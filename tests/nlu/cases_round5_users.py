"""Round 5b (issue 15): each mechanism fixed on the first-time users' table (dev6), checked on
phrasings of our own, in no direction set (a table pinned to unidic-lite, like cases_unseen.py).

Only the keys given are checked.
"""

from __future__ import annotations

E, F, U, R, Q, J = "emotion", "feedback", "undo", "replay", "unknown", "adjust"

ROUND5_USERS: list[tuple[str, dict[str, object]]] = [
    # --- a polite request put as a negative question negates nothing ---
    ("悲しそうに歩いてくれませんか", {"intent": E, "basic": "sad", "negated": False}),
    ("怒った感じでやってもらえない？", {"intent": E, "basic": "angry", "negated": False}),
    ("怯えた様子で歩いていただけませんか", {"intent": E, "basic": "fear", "negated": False}),
    ("嬉しそうにしないでくれる？", {"intent": E, "negated": True, "excluded": ["joy"]}),
    # --- an excess complained of beside a lowering direction: less, not ×1.3 ---
    ("怒りすぎ、少し控えめに", {"intent": E, "basic": "angry"}),
    ("落ち込みすぎだから、ちょっと抑えめで", {"intent": E, "basic": "sad"}),
    ("悲しすぎる感じで", {"intent": E, "basic": "sad", "intensity": 1.3}),
    # --- a posture word with a manner ending is still a posture ---
    ("猫背みたいにして", {"intent": J, "adjust": {"trunk_lean": 1.0}}),
    ("うつむき気味で", {"intent": J, "adjust": {"head_pitch": 1.0}}),
    ("胸を張ってる風に", {"intent": J, "adjust": {"trunk_lean": -1.0}}),
    ("肩を落とした感じで", {"intent": E, "basic": "sad"}),  # a body idiom of feeling stays a feeling
    # --- 「Xのはいいけど」 concedes; 「Xのは違う」 rejects ---
    ("怒ってるのはいいんだけど、もう少し強く", {"basic": "angry", "negated": False, "intensity": 1.245}),  # more of it (emotion or feedback)
    ("悲しい感じって違うよね", {"intent": F, "negated": True, "excluded": ["sad"]}),
    # --- a walk asked for as 〜ってできる？/〜って可能？/〜ってどう？ ---
    ("寂しげな雰囲気って出せる？", {"intent": E, "basic": "sad"}),
    ("ビクビクしてる感じって再現できますか", {"intent": E, "basic": "fear"}),
    ("落ち込んだ歩き方とかって可能ですか？", {"intent": E, "basic": "sad"}),
    ("ぷんぷん怒って歩くのはどうかな？", {"intent": E, "basic": "angry"}),
    ("どんな歩き方ができるの？", {"intent": "explain"}),
    ("この歩き方はどう？", {"intent": Q, "choices": []}),
    ("歩き方以外の動きもできる？", {"intent": "explain"}),
    # --- 膝をピンと: straight knees ---
    ("膝をぴんと伸ばして", {"intent": J, "adjust": {"knee_crouch": -1.0}}),
    # --- undo and replay with a request verb (くれる, もらえる) and 最初から ---
    ("３つ前に戻してもらえる？", {"intent": U, "undo_steps": 3}),
    ("さっきのに戻してくれる？", {"intent": U, "undo_steps": 1}),
    ("始めから流してもらえますか", {"intent": R}),
    # --- a feeling that describes another action's object: out of scope ---
    ("悲しい歌を歌って", {"intent": Q, "reply": "scope", "choices": []}),
    ("楽しい絵を描いて", {"intent": Q, "reply": "scope", "choices": []}),
    ("怒りながら叫んで", {"intent": E, "basic": "angry"}),  # a manner of the action stays a feeling
    # --- the person tells their day: small talk ---
    ("さっき上司に怒られてムカついたんだ", {"intent": Q, "reply": "chitchat", "choices": []}),
    ("今朝すごく怖い夢を見たんです", {"intent": Q, "reply": "chitchat", "choices": []}),
    ("昨日振られたみたいに歩いて", {"intent": E, "basic": "sad"}),
    ("今日は悲しい気分", {"intent": E, "basic": "sad"}),
    # --- kaomoji: the longest face decides ---
    ("(#ﾟДﾟ)ｺﾞﾙｧ", {"intent": E, "basic": "angry"}),
    ("(｀皿´)", {"intent": E, "basic": "angry"}),
    ("(ﾟДﾟ)", {"intent": E, "basic": "fear"}),
    # --- a word of two feelings narrowed by the line's cues only ---
    ("スピーチの前でドキドキしてる", {"intent": E, "basic": "fear"}),
    ("オーディション前の心臓バクバクな感じ", {"intent": E, "basic": "fear"}),
    ("ドキドキしながら", {"intent": Q, "choices": ["joy", "fear"]}),
    ("スピーチが成功したあと", {"intent": E, "basic": "joy"}),
    # --- a go-on judgement (その調子, その方向) + もっと + a feeling named: a degree of that feeling ---
    ("その調子でもっと怒って", {"intent": E, "basic": "angry", "intensity": 1.3}),
    ("この路線でもう少し悲しく", {"intent": E, "basic": "sad"}),
    ("その調子でもっと", {"intent": F, "feedback": "refine"}),
    # --- 〜ほどでもない / 〜ほどじゃない: the feeling, not that far ---
    ("怒鳴るほどじゃないけどイライラしてる", {"intent": E, "basic": "angry"}),
    ("泣くほどでもない悲しさ", {"intent": E, "basic": "sad"}),
    ("うきうきってほどじゃなく、しんみり", {"intent": E, "basic": "sad", "excluded": ["joy"]}),
]
