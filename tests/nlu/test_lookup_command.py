"""``actorsh lookup``: plain text and one JSON object."""

from __future__ import annotations

import json

import pytest

from actorsh.cli import main


def test_lookup_json(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["lookup", "全然違う、もっと怒って", "--json"]) == 0
    out = capsys.readouterr().out
    body = json.loads(out)
    assert out.count("\n") == 1
    assert (body["intent"], body["feedback"], body["basic"], body["intensity"]) == ("feedback", "coarse", "angry", 1.3)
    assert [s["step"] for s in body["steps"]][:3] == ["normalize", "tokens", "phrases"]


def test_lookup_text(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["lookup", "うれしそうに歩いて"]) == 0
    out = capsys.readouterr().out
    for needle in ("正規化", "形態素", "照合: 「うれしそう」は語彙の『嬉しい』と別の書き方で一致 → 喜び", "結果: 「嬉しい」（喜び）の気持ちで歩く指示です。"):
        assert needle in out, out
    assert "{" not in out and "intent" not in out and " via " not in out  # sentences, not a dict or English terms


@pytest.mark.parametrize(("text", "needles"), [
    ("全然違う、もっと怒って", ("決まった言い回し: 「全然違う」は評価「全然違う", "程度を表す言葉: 「もっと」 → 強さ ×1.3",
                            "結果: 評価「全然違う（別の大きなグループへ）」です。気持ちを「怒って」（怒り）に変えます（強さ 1.3）。")),
    ("こわごわ", ("入力全体が語彙の『こわごわ』と完全に一致 → 「こわごわ」（恐怖）",)),
    ("嬉しくない", ("と基本形で一致 → 喜び（打ち消されています）", "尋ねます", "質問: ")),
    ("ukiuki", ("正規化: ローマ字をかなにしました: 「ukiuki」 → 「うきうき」",)),
    ("戻して", ("結果: 戻す（一つ前の歩行へ）。",)),
    ("二つ前に戻して", ("指示: 戻す（2 つ前の歩行へ）", "結果: 戻す（2 つ前の歩行へ）。")),
    ("最初のに戻して", ("結果: 戻す（最初の歩行へ）。",)),
    ("もう少し強めに", ("程度を表す言葉: 「もう少し」・「強め」 → 強さ ×", "いまの気持ちのまま強さを変える指示です")),
    ("もっとゆっくり、大股で", ("歩き方の調整: 歩く速さ −、歩幅÷歩調 +", "いまの歩行の歩き方を変える指示です")),
    ("怒りじゃなくて悲しい感じ", ("→ 怒り（打ち消されています）", "（悲しみ）の気持ちで歩く指示です（怒りは入れない）。"),),
])
def test_lookup_reads_as_a_sentence_per_step(text: str, needles: tuple[str, ...],
                                            capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["lookup", text]) == 0
    out = capsys.readouterr().out
    for needle in needles:
        assert needle in out, out
    assert "{'" not in out and "via" not in out


def test_lookup_english_and_question(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["--lang", "en", "lookup", "てくてく"]) == 0
    out = capsys.readouterr().out
    assert "question: I don't know" in out and "result: not understood" in out


def test_lookup_reports_damaged_user_lexicon(capsys: pytest.CaptureFixture[str]) -> None:
    from actorsh.nlu.user_lexicon import default_path

    default_path().parent.mkdir(parents=True)
    default_path().write_text("{", "utf-8")
    assert main(["lookup", "うきうき", "--json"]) == 0
    captured = capsys.readouterr()
    assert json.loads(captured.out)["basic"] == "joy"
    assert "learned_words.json" in captured.err
    assert default_path().read_text("utf-8") == "{"
