"""The s-expression reader: structure, positions, case folding, comments and unbalanced parentheses."""

from __future__ import annotations

import pytest

from danli_plan.errors import DanliError, PDDLSyntaxError
from danli_plan.pddl.sexpr import SList, Symbol, read, where


def test_nested_lists_and_symbols() -> None:
    (root,) = read("(define (domain toy))")
    assert isinstance(root, SList)
    assert [type(item) for item in root.items] == [Symbol, SList]
    assert root.items[0].text == "define"
    inner = root.items[1]
    assert [s.text for s in inner.items] == ["domain", "toy"]


def test_positions_are_one_based_line_and_column() -> None:
    text = "(a\n  (b c)\n\td)"
    (root,) = read(text)
    assert (root.line, root.col) == (1, 1)
    a, b_list, d = root.items
    assert (a.line, a.col) == (1, 2)
    assert (b_list.line, b_list.col) == (2, 3)
    b, c = b_list.items
    assert (b.line, b.col) == (2, 4)
    assert (c.line, c.col) == (2, 6)
    assert (d.line, d.col) == (3, 2)  # a tab counts as one column


def test_symbols_are_lowercased_but_keep_their_raw_spelling() -> None:
    (root,) = read("(Goto Mug_0 ?From)")
    assert [s.text for s in root.items] == ["goto", "mug_0", "?from"]
    assert [s.raw for s in root.items] == ["Goto", "Mug_0", "?From"]
    assert str(root.items[0]) == "goto"


def test_comments_are_skipped_and_do_not_shift_positions() -> None:
    text = "; header (with parens)\n(a ; trailing ) comment\n b)"
    (root,) = read(text)
    assert [s.text for s in root.items] == ["a", "b"]
    assert (root.line, root.col) == (2, 1)
    assert (root.items[1].line, root.items[1].col) == (3, 2)


def test_crlf_line_endings() -> None:
    (root,) = read("(a\r\n b)")
    assert (root.items[1].line, root.items[1].col) == (2, 2)


def test_several_top_level_expressions_and_bare_symbols() -> None:
    nodes = read("(a) (b)\nx")
    assert [type(n) for n in nodes] == [SList, SList, Symbol]
    assert (nodes[1].line, nodes[1].col) == (1, 5)
    assert (nodes[2].line, nodes[2].col) == (2, 1)


@pytest.mark.parametrize("text", ["", "   \n", "; only a comment\n"])
def test_empty_input_reads_nothing(text: str) -> None:
    assert read(text) == []


def test_empty_list() -> None:
    (root,) = read("()")
    assert root == SList((), 1, 1)


def test_unclosed_parenthesis_points_at_the_open_one() -> None:
    with pytest.raises(PDDLSyntaxError) as info:
        read("(a\n  (b c\n", "dom.pddl")
    message = str(info.value)
    assert message.startswith("dom.pddl:2:3: ")
    assert "expected `)` to close this `(`, found the end of the file" in message


def test_unmatched_close_parenthesis_points_at_it() -> None:
    with pytest.raises(PDDLSyntaxError) as info:
        read("(a b)\n  )", "dom.pddl")
    assert str(info.value) == "dom.pddl:2:3: expected an expression, found `)` with no `(` to close"


def test_default_source_name_and_error_hierarchy() -> None:
    with pytest.raises(DanliError, match=r"^<string>:1:1: "):
        read("(")


def test_where() -> None:
    (root,) = read("\n  (x)")
    assert where("f.pddl", root) == "f.pddl:2:3"
    assert where("f.pddl", root.items[0]) == "f.pddl:2:4"
