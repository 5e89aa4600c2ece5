#include "ptdoe/reports/document.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ptdoe::reports {
namespace {

std::string escape_html(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

// Text shown as written in Markdown: the characters that open emphasis, code, links, raw HTML,
// entities or table cells are escaped, and control characters (a newline would end a heading or
// a table row) become spaces. At the start of a paragraph a #, +, - or = would open a block:
// escaped too.
std::string escape_markdown(const std::string& text, bool starts_block = false) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    const auto byte = static_cast<unsigned char>(c);
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '\\': case '`': case '*': case '_': case '[': case ']': case '|':
        out += '\\';
        out += c;
        break;
      default:
        if (byte < 0x20 || byte == 0x7f) out += ' ';
        else if (starts_block && i == 0 && (c == '#' || c == '+' || c == '-' || c == '=')) out += std::string("\\") + c;
        else out += c;
    }
  }
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read plot " + path.string());
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  // Inline SVG: drop the XML prolog and doctype, keep the <svg> element.
  const auto start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);
}

// Tables longer than this are folded (a click opens them; printing opens them all), so that the page
// is short by default and complete on demand.
constexpr std::size_t kFoldedRows = 12;

}  // namespace

void Document::heading(int level, std::string text) { blocks_.push_back({Block::Kind::Heading, level, std::move(text), {}, {}, {}}); }
void Document::paragraph(std::string text) { blocks_.push_back({Block::Kind::Paragraph, 0, std::move(text), {}, {}, {}}); }
void Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  blocks_.push_back({Block::Kind::Table, 0, {}, {}, std::move(header), std::move(rows)});
}
void Document::figure(std::string svg_path, std::string caption) {
  blocks_.push_back({Block::Kind::Figure, 0, std::move(caption), std::move(svg_path), {}, {}});
}

int Document::figure_count() const {
  int n = 0;
  for (const auto& b : blocks_) n += b.kind == Block::Kind::Figure;
  return n;
}

std::string Document::markdown() const {
  std::string out;
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: out += std::string(static_cast<std::size_t>(b.level), '#') + " " + escape_markdown(b.text) + "\n\n"; break;
      case Block::Kind::Paragraph: out += escape_markdown(b.text, true) + "\n\n"; break;
      case Block::Kind::Table: {
        out += "|";
        for (const auto& h : b.header) out.append(" ").append(escape_markdown(h)).append(" |");
        out += "\n|";
        for (std::size_t i = 0; i < b.header.size(); ++i) out += i == 0 ? " :--- |" : " ---: |";
        out += "\n";
        for (const auto& r : b.rows) {
          out += "|";
          for (const auto& c : r) out.append(" ").append(escape_markdown(c)).append(" |");
          out += "\n";
        }
        out += "\n";
        break;
      }
      case Block::Kind::Figure:
        out += "![" + escape_markdown(b.text) + "](" + b.path + ")\n\n*" + escape_markdown(b.text) + "*\n\n";
        break;
    }
  }
  return out;
}

std::string Document::html(const std::string& title, const std::filesystem::path& folder) const {
  std::string out =
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>" + escape_html(title) +
      "</title>\n<style>\n"
      "body{font-family:sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.4}\n"
      "table{border-collapse:collapse;margin:0.5em 0 1.2em;font-size:0.9em}\n"
      "th,td{border:1px solid #ccc;padding:0.2em 0.5em;text-align:right}th{background:#f0f0f0}\n"
      "td:first-child,th:first-child{text-align:left}\n"
      "figure{margin:1em 0}figure svg{max-width:100%;height:auto}figcaption{font-style:italic;font-size:0.9em}\n"
      "h1,h2,h3{color:#114}h2{border-bottom:1px solid #ccd;margin-top:2em;scroll-margin-top:3em}\n"
      "nav{position:sticky;top:0;background:#fff;border-bottom:1px solid #ccd;padding:0.4em 0;font-size:0.9em;z-index:1}\n"
      "nav a{margin-right:1em;white-space:nowrap;color:#114}\n"
      // A folded table: a checkbox (no script) shows it; printing shows them all.
      ".fold{display:none}.fold+label{cursor:pointer;color:#114;text-decoration:underline;display:inline-block;margin:0.3em 0}\n"
      ".fold:not(:checked)~.folded{display:none}\n"
      "p,figcaption{overflow-wrap:anywhere}\n"
      "@media (max-width:700px){body{margin:0.5em auto}table{display:block;overflow-x:auto}}\n"
      "@media print{nav,.fold+label{display:none}.folded{display:block!important}figure,table{break-inside:avoid}body{max-width:none}}\n"
      "</style>\n</head>\n<body>\n";
  // The navigation bar: a link to every section (second-level heading), each with its own anchor.
  std::vector<std::string> anchors;
  std::string nav;
  for (const auto& b : blocks_) {
    if (b.kind != Block::Kind::Heading || b.level != 2) continue;
    anchors.push_back("section-" + std::to_string(anchors.size() + 1));
    // A response's section is headed "NAME [unit], goal ...": the bar shows the name alone.
    nav += "<a href=\"#" + anchors.back() + "\">" + escape_html(b.text.substr(0, b.text.find(" ["))) + "</a>\n";
  }
  if (!nav.empty()) out += "<nav>" + nav + "</nav>\n";
  std::size_t section = 0, folded = 0;
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading: {
        std::string tag = "h";
        tag += std::to_string(b.level);
        const std::string id = b.level == 2 ? " id=\"" + anchors[section++] + "\"" : "";
        out.append("<").append(tag).append(id).append(">").append(escape_html(b.text)).append("</").append(tag).append(">\n");
        break;
      }
      case Block::Kind::Paragraph: out += "<p>" + escape_html(b.text) + "</p>\n"; break;
      case Block::Kind::Table:
        if (b.rows.size() > kFoldedRows) {
          const std::string id = "fold-" + std::to_string(++folded);
          out += "<div><input type=\"checkbox\" class=\"fold\" id=\"" + id + "\"><label for=\"" + id + "\">" + std::to_string(b.rows.size()) +
                 " rows: show or hide the table</label>\n<div class=\"folded\">\n";
        }
        out += "<table>\n<tr>";
        for (const auto& h : b.header) out += "<th>" + escape_html(h) + "</th>";
        out += "</tr>\n";
        for (const auto& r : b.rows) {
          out += "<tr>";
          for (const auto& c : r) out += "<td>" + escape_html(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        if (b.rows.size() > kFoldedRows) out += "</div></div>\n";
        break;
      case Block::Kind::Figure:
        out += "<figure class=\"plot\">\n" + read_file(folder / b.path) + "\n<figcaption>" + escape_html(b.text) +
               "</figcaption>\n</figure>\n";
        break;
    }
  }
  return out + "</body>\n</html>\n";
}

}  // namespace ptdoe::reports
