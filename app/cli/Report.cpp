#include "Report.h"

#include <QJsonDocument>

#include <algorithm>
#include <cstdio>

namespace sf::cli {

void Report::print(bool json) const {
    if (json) {
        const QByteArray text = QJsonDocument(fields_).toJson(QJsonDocument::Compact);
        std::fwrite(text.constData(), 1, static_cast<std::size_t>(text.size()), stdout);
        std::fputc('\n', stdout);
        return;
    }
    int width = 0;
    for (auto it = fields_.begin(); it != fields_.end(); ++it)
        width = std::max(width, static_cast<int>(it.key().size()));
    for (auto it = fields_.begin(); it != fields_.end(); ++it) {
        QString value;
        if (it.value().isArray() || it.value().isObject()) {
            const QJsonDocument doc = it.value().isArray() ? QJsonDocument(it.value().toArray())
                                                           : QJsonDocument(it.value().toObject());
            value = QString::fromUtf8(doc.toJson(QJsonDocument::Compact)).replace(",", ", ");
        } else
            value = it.value().toVariant().toString();
        std::printf("%-*s  %s\n", width, it.key().toUtf8().constData(), value.toUtf8().constData());
    }
}

QJsonArray toJson(const Eigen::Vector3d& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

} // namespace sf::cli
